#include "libopt/relaxation.h"

#include <algorithm>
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

// Pads the parameter columns of a derivative matrix with one more column
// (the appended parameter s), zero unless given.
Eigen::MatrixXd with_column(const Eigen::MatrixXd& a, double value) {
  Eigen::MatrixXd out(a.rows(), a.cols() + 1);
  out.leftCols(a.cols()) = a;
  out.col(a.cols()).setConstant(value);
  return out;
}

Eigen::MatrixXd with_zero_row_column(const Eigen::MatrixXd& h) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(h.rows() + 1, h.cols() + 1);
  out.topLeftCorner(h.rows(), h.cols()) = h;
  return out;
}

// A phase whose path constraints are g − s (s the last parameter). The
// relaxation is linear in s: the Hessian only grows by a zero row and column.
class RelaxedPathPhase final : public PhaseModel {
 public:
  explicit RelaxedPathPhase(std::shared_ptr<const PhaseModel> inner) : inner_(std::move(inner)) {}
  int num_states() const override { return inner_->num_states(); }
  int num_controls() const override { return inner_->num_controls(); }
  int num_path_constraints() const override { return inner_->num_path_constraints(); }
  bool has_running_cost() const override { return inner_->has_running_cost(); }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                PhaseVariables vars, const PhaseWeights* weights,
                PhaseEvaluation* out) const override {
    const Eigen::Index np = p.size() - 1;
    inner_->evaluate(t, x, u, p.head(np), order, vars, weights, out);
    const double s = p(np);
    out->g.array() -= s;
    if (order != DerivativeOrder::kValue && vars == PhaseVariables::kAll) {
      out->df = with_column(out->df, 0.0);
      out->dL = with_column(out->dL, 0.0);
      out->dg = with_column(out->dg, -1.0);
      if (order == DerivativeOrder::kSecond) out->hessian = with_zero_row_column(out->hessian);
    }
    out->finite = out->finite && std::isfinite(s);
  }
  bool control_guess(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd& p, Eigen::VectorXd& u) const override {
    return inner_->control_guess(t, x, lambda, p.head(p.size() - 1), u);
  }

 private:
  std::shared_ptr<const PhaseModel> inner_;
};

// An event that sees one more parameter s; with `weight` > 0 its cost gains
// weight · s (the final event of the relaxed problem).
class ExtraParameterEvent final : public EventModel {
 public:
  ExtraParameterEvent(std::shared_ptr<const EventModel> inner, double weight)
      : inner_(std::move(inner)), weight_(weight) {}
  int num_constraints() const override { return inner_->num_constraints(); }
  bool has_cost() const override { return weight_ > 0 || inner_->has_cost(); }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                double cost_weight, const Eigen::VectorXd* nu,
                EventEvaluation* out) const override {
    const Eigen::Index np = p.size() - 1;
    inner_->evaluate(t, x_minus, x_plus, p.head(np), order, cost_weight, nu, out);
    out->phi += weight_ * p(np);
    if (order != DerivativeOrder::kValue) {
      out->dpsi = with_column(out->dpsi, 0.0);
      out->dphi = with_column(out->dphi, weight_);
      if (order == DerivativeOrder::kSecond) out->hessian = with_zero_row_column(out->hessian);
    }
    out->finite = out->finite && std::isfinite(out->phi);
  }

 private:
  std::shared_ptr<const EventModel> inner_;
  double weight_;
};

}  // namespace

OcpProblem relax_path_constraints(const OcpProblem& problem, double objective_weight, int* parameter,
                                  double lower) {
  const std::string why = problem.validate();
  if (!why.empty()) throw std::invalid_argument("relax_path_constraints: invalid problem: " + why);
  if (!(objective_weight > 0.0) || !std::isfinite(objective_weight))
    throw std::invalid_argument("relax_path_constraints: the objective weight must be positive "
                                "and finite (got " + std::to_string(objective_weight) + ")");
  int total = 0;
  for (int k = 0; k < problem.num_phases(); ++k) total += problem.phase(k).num_path_constraints();
  if (total == 0)
    throw std::invalid_argument("relax_path_constraints: the problem has no path constraint to relax");
  OcpProblem out;
  for (int k = 0; k < problem.num_phases(); ++k)
    out.add_phase(std::make_shared<RelaxedPathPhase>(problem.phase_model(k)), problem.phase_options(k));
  // J'/cost_scale' = w J/cost_scale + s with cost_scale' = cost_scale / w:
  // J' = J + cost_scale' s, added at the final event.
  const double cost_scale = problem.cost_scale() / objective_weight;
  const int last = problem.num_events() - 1;
  for (int e = 0; e <= last; ++e)
    out.set_event(e, std::make_shared<ExtraParameterEvent>(problem.event_model(e), e == last ? cost_scale : 0.0),
                  problem.event_time(e), problem.event_options(e));
  for (int i = 0; i < problem.num_parameters(); ++i) out.add_parameter(problem.parameter(i));
  if (!std::isfinite(lower))
    throw std::invalid_argument("relax_path_constraints: the lower bound of s must be finite");
  const int s = out.add_parameter(ParameterSpec::free("path_violation", std::max(lower, 0.0), lower, INFINITY, 1.0));
  if (parameter) *parameter = s;
  out.set_time_scale(problem.time_scale());
  out.set_cost_scale(cost_scale);
  return out;
}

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
