#include "libopt/relaxation.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace libopt {

namespace {

// An event whose relaxed constraints are a penalty ½ Σ c_i ψ_i² in its cost
// (c_i = cost_scale' / s_i², so that the scaled penalty is ½ Σ (ψ_i/s_i)²).
// Derivatives come from the wrapped event's own AD:
//   ∂φ'/∂v  = ∂φ/∂v + Σ c_i ψ_i ∂ψ_i/∂v
//   ∂²(wφ' + νᵀψ_kept) = ∂²(wφ + Σ_kept ν_i ψ_i + Σ_relaxed w c_i ψ_i ψ_i)
//                        + w Σ_relaxed c_i ∂ψ_iᵀ ∂ψ_i
class RelaxedEvent final : public EventModel {
 public:
  RelaxedEvent(std::shared_ptr<const EventModel> inner, std::vector<int> kept,
               std::vector<int> relaxed, Eigen::VectorXd weights)
      : inner_(std::move(inner)),
        kept_(std::move(kept)),
        relaxed_(std::move(relaxed)),
        weights_(std::move(weights)) {}

  int num_constraints() const override { return static_cast<int>(kept_.size()); }
  bool has_cost() const override { return true; }

  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                double cost_weight, const Eigen::VectorXd* nu,
                EventEvaluation* out) const override {
    EventEvaluation full;
    if (order == DerivativeOrder::kSecond) {
      // The Hessian weights of the relaxed rows depend on ψ: values first.
      EventEvaluation values;
      inner_->evaluate(t, x_minus, x_plus, p, DerivativeOrder::kValue, 0.0, nullptr, &values);
      Eigen::VectorXd nu_full = Eigen::VectorXd::Zero(inner_->num_constraints());
      for (size_t i = 0; i < kept_.size(); ++i)
        if (nu && static_cast<Eigen::Index>(i) < nu->size()) nu_full(kept_[i]) = (*nu)(i);
      for (size_t i = 0; i < relaxed_.size(); ++i)
        nu_full(relaxed_[i]) = cost_weight * weights_(i) * values.psi(relaxed_[i]);
      inner_->evaluate(t, x_minus, x_plus, p, order, cost_weight, &nu_full, &full);
    } else {
      inner_->evaluate(t, x_minus, x_plus, p, order, cost_weight, nullptr, &full);
    }
    const bool derivatives = order != DerivativeOrder::kValue;
    out->psi.resize(num_constraints());
    if (derivatives) out->dpsi.resize(num_constraints(), full.dpsi.cols());
    for (size_t i = 0; i < kept_.size(); ++i) {
      out->psi(i) = full.psi(kept_[i]);
      if (derivatives) out->dpsi.row(i) = full.dpsi.row(kept_[i]);
    }
    out->phi = full.phi;
    if (derivatives) out->dphi = full.dphi;
    for (size_t i = 0; i < relaxed_.size(); ++i) {
      const double psi = full.psi(relaxed_[i]);
      out->phi += 0.5 * weights_(i) * psi * psi;
      if (derivatives) out->dphi += weights_(i) * psi * full.dpsi.row(relaxed_[i]);
    }
    if (order == DerivativeOrder::kSecond) {
      out->hessian = std::move(full.hessian);
      for (size_t i = 0; i < relaxed_.size(); ++i) {
        const auto g = full.dpsi.row(relaxed_[i]);
        out->hessian.noalias() += (cost_weight * weights_(i)) * g.transpose() * g;
      }
    }
    out->finite = std::isfinite(out->phi) && out->psi.allFinite() &&
                  (!derivatives || (out->dpsi.allFinite() && out->dphi.allFinite())) &&
                  (order != DerivativeOrder::kSecond || out->hessian.allFinite());
  }

 private:
  std::shared_ptr<const EventModel> inner_;
  std::vector<int> kept_, relaxed_;
  Eigen::VectorXd weights_;
};

}  // namespace

OcpProblem relax_event_constraints(const OcpProblem& problem, int event, std::vector<int> relaxed,
                                   double objective_weight) {
  const std::string why = problem.validate();
  if (!why.empty()) throw std::invalid_argument("relax_event_constraints: invalid problem: " + why);
  if (event < 0 || event >= problem.num_events())
    throw std::invalid_argument("relax_event_constraints: event " + std::to_string(event) +
                                " out of range (the problem has " +
                                std::to_string(problem.num_events()) + " events)");
  if (!(objective_weight > 0.0) || !std::isfinite(objective_weight))
    throw std::invalid_argument("relax_event_constraints: the objective weight must be positive "
                                "and finite (got " + std::to_string(objective_weight) + ")");
  const int nc = problem.event(event).num_constraints();
  if (relaxed.empty())
    for (int i = 0; i < nc; ++i) relaxed.push_back(i);
  std::vector<bool> is_relaxed(nc, false);
  for (int i : relaxed) {
    if (i < 0 || i >= nc)
      throw std::invalid_argument("relax_event_constraints: constraint " + std::to_string(i) +
                                  " of event '" + problem.event_name(event) +
                                  "' out of range (it has " + std::to_string(nc) + ")");
    if (is_relaxed[i])
      throw std::invalid_argument("relax_event_constraints: constraint " + std::to_string(i) +
                                  " listed twice");
    is_relaxed[i] = true;
  }
  OcpProblem out = problem;
  // J'/cost_scale' = w J/cost_scale + penalty: scale the cost down by w.
  const double cost_scale = problem.cost_scale() / objective_weight;
  out.set_cost_scale(cost_scale);
  const Eigen::VectorXd scale = problem.constraint_scale(event);
  std::vector<int> kept;
  Eigen::VectorXd weights(static_cast<Eigen::Index>(relaxed.size()));
  for (int i = 0; i < nc; ++i)
    if (!is_relaxed[i]) kept.push_back(i);
  for (size_t i = 0; i < relaxed.size(); ++i)
    weights(static_cast<Eigen::Index>(i)) = cost_scale / (scale(relaxed[i]) * scale(relaxed[i]));
  EventOptions options = problem.event_options(event);
  options.constraint_scale.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) options.constraint_scale(i) = scale(kept[i]);
  options.name += " (relaxed)";
  out.set_event(event,
                std::make_shared<RelaxedEvent>(problem.event_model(event), std::move(kept),
                                               std::move(relaxed), std::move(weights)),
                problem.event_time(event), std::move(options));
  return out;
}

}  // namespace libopt
