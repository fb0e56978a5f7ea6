// A control made a state driven by its rate (see control_rate.h).
#include "libopt/control_rate.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace libopt {

namespace {

class ControlRatePhase final : public PhaseModel {
 public:
  ControlRatePhase(std::shared_ptr<const PhaseModel> base, int control, double weight)
      : base_(std::move(base)), c_(control), weight_(weight) {}

  int num_states() const override { return base_->num_states() + 1; }
  int num_controls() const override { return base_->num_controls(); }
  int num_path_constraints() const override { return base_->num_path_constraints(); }
  bool has_running_cost() const override { return true; }
  // The indirect path does not use this phase (its control is the rate).
  bool control_guess(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                     Eigen::VectorXd&) const override {
    return false;
  }

  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& xa, const Eigen::Ref<const Eigen::VectorXd>& ua,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order, PhaseVariables vars,
                const PhaseWeights* weights, PhaseEvaluation* out) const override {
    const int n = base_->num_states(), m = base_->num_controls(), np = static_cast<int>(p.size());
    const double w = ua(c_);
    Eigen::VectorXd u = ua;
    u(c_) = xa(n);
    // The base is differentiated in (x, u, t, p) whenever the rate phase is
    // differentiated at all: u_c is a state of this phase.
    const bool all = vars == PhaseVariables::kAll;
    const PhaseVariables base_vars = order == DerivativeOrder::kValue ? vars : PhaseVariables::kAll;
    PhaseWeights bw;
    const PhaseWeights* bwp = nullptr;
    if (weights) {
      bw.running_cost = weights->running_cost;
      if (weights->dynamics.size()) bw.dynamics = weights->dynamics.head(n);
      bw.path_constraints = weights->path_constraints;
      bwp = &bw;
    }
    PhaseEvaluation b;
    base_->evaluate(t, xa.head(n), u, p, order, base_vars, bwp, &b);
    out->f.resize(n + 1);
    out->f.head(n) = b.f;
    out->f(n) = w;
    out->L = b.L + weight_ * w * w;
    out->g = b.g;
    if (order != DerivativeOrder::kValue) {
      // Column of each base variable (x, u, t, p) in this phase's variables.
      const int nb = n + m + 1 + np;
      std::vector<int> col(nb, -1);
      int wcol = 0;
      if (all) {
        for (int i = 0; i < n; ++i) col[i] = i;
        col[n + c_] = n;
        for (int j = 0; j < m; ++j)
          if (j != c_) col[n + j] = n + 1 + j;
        for (int i = n + m; i < nb; ++i) col[i] = i + 1;
        wcol = n + 1 + c_;
      } else {
        for (int j = 0; j < m; ++j)
          if (j != c_) col[n + j] = j;
        wcol = c_;
      }
      const int na = all ? nb + 1 : m;
      out->df.setZero(n + 1, na);
      out->dL.setZero(na);
      out->dg.setZero(b.g.size(), na);
      for (int i = 0; i < nb; ++i) {
        if (col[i] < 0) continue;
        out->df.col(col[i]).head(n) = b.df.col(i);
        if (b.dL.size()) out->dL(col[i]) = b.dL(i);
        if (b.dg.cols()) out->dg.col(col[i]) = b.dg.col(i);
      }
      out->df(n, wcol) = 1.0;
      out->dL(wcol) += 2.0 * weight_ * w;
      if (order == DerivativeOrder::kSecond) {
        out->hessian.setZero(na, na);
        for (int i = 0; i < nb; ++i) {
          if (col[i] < 0) continue;
          for (int j = 0; j < nb; ++j)
            if (col[j] >= 0) out->hessian(col[i], col[j]) = b.hessian(i, j);
        }
        if (weights) out->hessian(wcol, wcol) += 2.0 * weight_ * weights->running_cost;
      }
    }
    out->finite = b.finite && std::isfinite(w) && std::isfinite(out->L);
  }

 private:
  std::shared_ptr<const PhaseModel> base_;
  int c_;
  double weight_;
};

}  // namespace

std::shared_ptr<const PhaseModel> make_control_rate_phase(std::shared_ptr<const PhaseModel> base, int control,
                                                          double weight) {
  if (!base) throw std::invalid_argument("make_control_rate_phase: no phase model");
  if (control < 0 || control >= base->num_controls())
    throw std::invalid_argument("make_control_rate_phase: control " + std::to_string(control) +
                                " out of range (the phase has " + std::to_string(base->num_controls()) + ")");
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw std::invalid_argument("make_control_rate_phase: the weight must be finite and non-negative");
  return std::make_shared<ControlRatePhase>(std::move(base), control, weight);
}

}  // namespace libopt
