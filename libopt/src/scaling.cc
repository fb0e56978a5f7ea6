#include "libopt/scaling.h"

namespace libopt {

namespace {
thread_local const Eigen::VectorXd* g_parameter_override = nullptr;
}  // namespace

ParameterOverride::ParameterOverride(const Eigen::VectorXd* parameters)
    : previous_(g_parameter_override) {
  g_parameter_override = parameters;
}

ParameterOverride::~ParameterOverride() { g_parameter_override = previous_; }

const Eigen::VectorXd& ParameterOverride::active(const Eigen::VectorXd& statement) {
  const Eigen::VectorXd* o = g_parameter_override;
  return o && o->size() == statement.size() ? *o : statement;
}

Eigen::VectorXd parameters_with_free(const OcpProblem& problem,
                                     const Eigen::Ref<const Eigen::VectorXd>& free_scaled) {
  Eigen::VectorXd p = problem.parameters();
  const std::vector<int> free = problem.free_parameters();
  for (size_t j = 0; j < free.size(); ++j)
    p(free[j]) = problem.parameter(free[j]).scale * free_scaled(static_cast<Eigen::Index>(j));
  return p;
}

Eigen::VectorXd parameter_column_scale(const OcpProblem& problem) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(problem.num_parameters());
  for (int i : problem.free_parameters()) s(i) = problem.parameter(i).scale;
  return s;
}

ScaledPhase::ScaledPhase(const OcpProblem& problem, int phase)
    : model_(&problem.phase(phase)),
      D_(problem.state_scale(phase)),
      p_(problem.parameters()),
      ps_(parameter_column_scale(problem)),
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
  // Called at every collocation point and in every step of the control
  // solve: the scratch vectors are reused per thread (any size) and
  // the scaling is applied in place, so that nothing is allocated here.
  thread_local Eigen::VectorXd xp;  // keeps its storage: no allocation per call
  xp = x.cwiseProduct(D_);
  // S̃ = w_L L̃ + w_fᵀ f̃ + w_gᵀ g̃ equals S with these physical weights
  // (reused per thread: their vectors keep their storage).
  thread_local PhaseWeights physical;
  const bool weighted = weights && order == DerivativeOrder::kSecond;
  if (weighted) {
    physical.running_cost = weights->running_cost * T_ / J_;
    physical.dynamics.resize(weights->dynamics.size());
    for (Eigen::Index i = 0; i < weights->dynamics.size(); ++i)
      physical.dynamics(i) = T_ * weights->dynamics(i) / D_(i);
    physical.path_constraints = weights->path_constraints;
  }
  model_->evaluate(T_ * t, xp, u, ParameterOverride::active(p_), order, vars, weighted ? &physical : nullptr, out);
  for (int i = 0; i < n_; ++i) out->f(i) *= T_ / D_(i);
  out->L *= T_ / J_;
  if (order == DerivativeOrder::kValue) return;
  // Chain factors of the derivative columns: x̃ → D, t̃ → T.
  const int nv = static_cast<int>(out->df.cols());
  thread_local Eigen::VectorXd c;
  c.setOnes(nv);
  if (vars == PhaseVariables::kAll) {
    c.head(n_) = D_;
    c(n_ + m_) = T_;
    c.tail(ps_.size()) = ps_;
  }
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < n_; ++i) out->df(i, j) *= T_ / D_(i) * c(j);
    out->dL(j) *= T_ / J_ * c(j);
    for (Eigen::Index i = 0; i < out->dg.rows(); ++i) out->dg(i, j) *= c(j);
  }
  if (order == DerivativeOrder::kSecond) {
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nv; ++i) out->hessian(i, j) *= c(i) * c(j);
  }
}

ScaledEvent::ScaledEvent(const OcpProblem& problem, int event)
    : model_(&problem.event(event)),
      C_(problem.constraint_scale(event)),
      p_(problem.parameters()),
      ps_(parameter_column_scale(problem)),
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
  model_->evaluate(T_ * t, x_minus.cwiseProduct(Dm_), x_plus.cwiseProduct(Dp_),
                   ParameterOverride::active(p_), order,
                   cost_weight / J_, nu ? &nu_physical : nullptr, out);
  out->psi = out->psi.cwiseQuotient(C_);
  out->phi /= J_;
  if (order == DerivativeOrder::kValue) return;
  const int nm = num_minus(), npl = num_plus();
  Eigen::VectorXd c = Eigen::VectorXd::Ones(out->dpsi.cols());
  c(0) = T_;
  c.segment(1, nm) = Dm_;
  c.segment(1 + nm, npl) = Dp_;
  c.tail(ps_.size()) = ps_;
  out->dpsi = C_.cwiseInverse().asDiagonal() * out->dpsi * c.asDiagonal();
  out->dphi = (out->dphi * c.asDiagonal()) / J_;
  if (order == DerivativeOrder::kSecond) {
    out->hessian = c.asDiagonal() * out->hessian * c.asDiagonal();
  }
}

}  // namespace libopt
