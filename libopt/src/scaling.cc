#include "libopt/scaling.h"

#include <vector>

namespace libopt {

namespace {
thread_local const Eigen::VectorXd* g_parameter_override = nullptr;

// Per-thread scratch that keeps its storage across evaluations of phases
// and events of different sizes (a vector resized in turn between two
// sizes would reallocate every time): one entry per size met, found by a
// linear search over the few there are.
Eigen::VectorXd& sized(std::vector<Eigen::VectorXd>& cache, Eigen::Index n) {
  for (Eigen::VectorXd& v : cache)
    if (v.size() == n) return v;
  cache.emplace_back(n);
  return cache.back();
}

PhaseWeights& sized(std::vector<PhaseWeights>& cache, Eigen::Index n, Eigen::Index ng) {
  for (PhaseWeights& w : cache)
    if (w.dynamics.size() == n && w.path_constraints.size() == ng) return w;
  cache.emplace_back();
  cache.back().dynamics.resize(n);
  cache.back().path_constraints.resize(ng);
  return cache.back();
}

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
  thread_local std::vector<Eigen::VectorXd> xp_cache, c_cache;
  Eigen::VectorXd& xp = sized(xp_cache, x.size());
  xp = x.cwiseProduct(D_);
  // S̃ = w_L L̃ + w_fᵀ f̃ + w_gᵀ g̃ equals S with these physical weights.
  thread_local std::vector<PhaseWeights> weights_cache;
  const bool weighted = weights && order == DerivativeOrder::kSecond;
  PhaseWeights* physical = nullptr;
  if (weighted) {
    physical = &sized(weights_cache, weights->dynamics.size(), weights->path_constraints.size());
    physical->running_cost = weights->running_cost * T_ / J_;
    for (Eigen::Index i = 0; i < weights->dynamics.size(); ++i)
      physical->dynamics(i) = T_ * weights->dynamics(i) / D_(i);
    physical->path_constraints = weights->path_constraints;
  }
  model_->evaluate(T_ * t, xp, u, ParameterOverride::active(p_), order, vars, physical, out);
  for (int i = 0; i < n_; ++i) out->f(i) *= T_ / D_(i);
  out->L *= T_ / J_;
  if (order == DerivativeOrder::kValue) return;
  // Chain factors of the derivative columns: x̃ → D, t̃ → T.
  const int nv = static_cast<int>(out->df.cols());
  Eigen::VectorXd& c = sized(c_cache, nv);
  c.setOnes();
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
  // As ScaledPhase::evaluate: per-thread scratch and in-place scaling, so
  // that the direct transcription's callbacks allocate nothing.
  thread_local std::vector<Eigen::VectorXd> nu_cache, xm_cache, xp_cache, c_cache;
  Eigen::VectorXd* nu_physical = nullptr;
  if (nu) {
    nu_physical = &sized(nu_cache, nu->size());
    *nu_physical = nu->cwiseQuotient(C_);
  }
  Eigen::VectorXd& xm = sized(xm_cache, x_minus.size());
  Eigen::VectorXd& xp = sized(xp_cache, x_plus.size());
  xm = x_minus.cwiseProduct(Dm_);
  xp = x_plus.cwiseProduct(Dp_);
  model_->evaluate(T_ * t, xm, xp, ParameterOverride::active(p_), order, cost_weight / J_, nu_physical, out);
  out->psi.array() /= C_.array();
  out->phi /= J_;
  if (order == DerivativeOrder::kValue) return;
  const int nm = num_minus(), npl = num_plus();
  Eigen::VectorXd& c = sized(c_cache, out->dpsi.cols());
  c.setOnes();
  c(0) = T_;
  c.segment(1, nm) = Dm_;
  c.segment(1 + nm, npl) = Dp_;
  c.tail(ps_.size()) = ps_;
  // The products in the order of diag(1/C) · ∂ψ · diag(c), ∂φ · diag(c) / J
  // and diag(c) · H · diag(c), so that the values are those of the
  // expression forms, bit for bit.
  for (Eigen::Index j = 0; j < out->dpsi.cols(); ++j) {
    for (Eigen::Index i = 0; i < out->dpsi.rows(); ++i) out->dpsi(i, j) = (1.0 / C_(i)) * out->dpsi(i, j) * c(j);
    out->dphi(j) = out->dphi(j) * c(j) / J_;
  }
  if (order == DerivativeOrder::kSecond) {
    for (Eigen::Index j = 0; j < out->hessian.cols(); ++j)
      for (Eigen::Index i = 0; i < out->hessian.rows(); ++i) out->hessian(i, j) = c(i) * out->hessian(i, j) * c(j);
  }
}

}  // namespace libopt
