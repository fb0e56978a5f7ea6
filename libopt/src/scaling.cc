#include "libopt/scaling.h"

namespace libopt {

ScaledPhase::ScaledPhase(const OcpProblem& problem, int phase)
    : model_(&problem.phase(phase)),
      D_(problem.state_scale(phase)),
      p_(problem.parameters()),
      T_(problem.time_scale()),
      J_(problem.cost_scale()),
      n_(model_->num_states()),
      m_(model_->num_controls()),
      ng_(model_->num_path_constraints()) {}

Eigen::VectorXd ScaledPhase::physical_costate(const Eigen::VectorXd& lambda_scaled) const {
  return J_ * lambda_scaled.cwiseQuotient(D_);
}

Eigen::VectorXd ScaledPhase::scaled_costate(const Eigen::VectorXd& lambda) const {
  return lambda.cwiseProduct(D_) / J_;
}

void ScaledPhase::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& u, DerivativeOrder order,
                           PhaseVariables vars, const PhaseWeights* weights,
                           PhaseEvaluation* out) const {
  const Eigen::VectorXd xp = x.cwiseProduct(D_);
  PhaseWeights physical;
  if (weights && order == DerivativeOrder::kSecond) {
    // S̃ = w_L L̃ + w_fᵀ f̃ + w_gᵀ g̃ equals S with these physical weights.
    physical.running_cost = weights->running_cost * T_ / J_;
    if (weights->dynamics.size()) physical.dynamics = T_ * weights->dynamics.cwiseQuotient(D_);
    physical.path_constraints = weights->path_constraints;
  }
  model_->evaluate(T_ * t, xp, u, p_, order, vars, weights ? &physical : nullptr, out);
  const Eigen::ArrayXd fscale = T_ / D_.array();
  out->f.array() *= fscale;
  out->L *= T_ / J_;
  if (order == DerivativeOrder::kValue) return;
  // Chain factors of the derivative columns.
  const int nv = static_cast<int>(out->df.cols());
  Eigen::ArrayXd c = Eigen::ArrayXd::Ones(nv);
  if (vars == PhaseVariables::kAll) {
    c.head(n_) = D_.array();
    c(n_ + m_) = T_;
  }
  out->df = (fscale.matrix().asDiagonal() * out->df) * c.matrix().asDiagonal();
  out->dL = (T_ / J_) * (out->dL.array() * c.transpose()).matrix();
  out->dg = out->dg * c.matrix().asDiagonal();
  if (order == DerivativeOrder::kSecond) {
    out->hessian = c.matrix().asDiagonal() * out->hessian * c.matrix().asDiagonal();
  }
}

ScaledEvent::ScaledEvent(const OcpProblem& problem, int event)
    : model_(&problem.event(event)),
      C_(problem.constraint_scale(event)),
      p_(problem.parameters()),
      T_(problem.time_scale()),
      J_(problem.cost_scale()),
      nc_(model_->num_constraints()) {
  if (event > 0) Dm_ = problem.state_scale(event - 1);
  if (event < problem.num_phases()) Dp_ = problem.state_scale(event);
}

void ScaledEvent::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                           const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                           DerivativeOrder order, double cost_weight, const Eigen::VectorXd* nu,
                           EventEvaluation* out) const {
  Eigen::VectorXd nu_physical;
  if (nu) nu_physical = nu->cwiseQuotient(C_);
  model_->evaluate(T_ * t, x_minus.cwiseProduct(Dm_), x_plus.cwiseProduct(Dp_), p_, order,
                   cost_weight / J_, nu ? &nu_physical : nullptr, out);
  out->psi = out->psi.cwiseQuotient(C_);
  out->phi /= J_;
  if (order == DerivativeOrder::kValue) return;
  const int nm = num_minus(), npl = num_plus();
  Eigen::VectorXd c = Eigen::VectorXd::Ones(out->dpsi.cols());
  c(0) = T_;
  c.segment(1, nm) = Dm_;
  c.segment(1 + nm, npl) = Dp_;
  out->dpsi = C_.cwiseInverse().asDiagonal() * out->dpsi * c.asDiagonal();
  out->dphi = (out->dphi * c.asDiagonal()) / J_;
  if (order == DerivativeOrder::kSecond) {
    out->hessian = c.asDiagonal() * out->hessian * c.asDiagonal();
  }
}

}  // namespace libopt
