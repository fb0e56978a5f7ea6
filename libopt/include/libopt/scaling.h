#pragma once
// Evaluation of a problem's phase and event functions in the non-dimensional
// variables the solvers work with (see OcpProblem): t̃ = t/T, x̃ = x/D,
// L̃ = (T/J) L, f̃ = (T/D) f, g̃ = g/G, φ̃ = φ/J, ψ̃ = ψ/C. Weights and
// derivatives are all with respect to the scaled quantities. Shared by the
// indirect and the direct paths so both see the same scaled problem.
//
// Free static parameters (ParameterKind::kFree) are solver variables
// p̃_i = p_i / s_i (s_i = ParameterSpec::scale): the derivative columns of
// every parameter i are with respect to p̃_i (chain factor s_i; 1 for fixed
// and homotopy parameters, which no solver differentiates). Their values
// come from the statement unless a ParameterOverride is active.

#include <Eigen/Core>

#include "libopt/ocp.h"

namespace libopt {

// While alive, every ScaledPhase/ScaledEvent evaluation on this thread
// uses `parameters` (physical, all of the statement's parameters) instead
// of the statement's values: the solvers set it from their iterate's free
// parameters before evaluating, which reaches evaluations they do not call
// directly (the indirect control solve). Nested guards restore the outer
// one. An override whose size differs from a statement's parameter count
// is ignored by that statement's evaluations.
class ParameterOverride {
 public:
  explicit ParameterOverride(const Eigen::VectorXd* parameters);
  ~ParameterOverride();
  ParameterOverride(const ParameterOverride&) = delete;
  ParameterOverride& operator=(const ParameterOverride&) = delete;
  // The parameters an evaluation of a statement with `statement` uses.
  static const Eigen::VectorXd& active(const Eigen::VectorXd& statement);

 private:
  const Eigen::VectorXd* previous_;
};

// The statement's parameters with the free ones set from scaled values
// p̃ (in OcpProblem::free_parameters() order): p_i = s_i p̃.
Eigen::VectorXd parameters_with_free(const OcpProblem& problem,
                                     const Eigen::Ref<const Eigen::VectorXd>& free_scaled);
// Column chain factor of each parameter (s_i for free ones, else 1).
Eigen::VectorXd parameter_column_scale(const OcpProblem& problem);

class ScaledPhase {
 public:
  ScaledPhase(const OcpProblem& problem, int phase);
  int num_states() const { return n_; }
  int num_controls() const { return m_; }
  int num_path_constraints() const { return ng_; }
  const PhaseModel& model() const { return *model_; }
  // Derivative columns: kAll → (x̃, u, t̃, p), kControls → u.
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u, DerivativeOrder order,
                PhaseVariables vars, const PhaseWeights* weights, PhaseEvaluation* out) const;
  // Physical ↔ scaled conversions.
  double time_scale() const { return T_; }
  const Eigen::VectorXd& state_scale() const { return D_; }
  // Physical costate from scaled: λ = (J/D) λ̃.
  Eigen::VectorXd physical_costate(const Eigen::VectorXd& lambda_scaled) const;
  Eigen::VectorXd scaled_costate(const Eigen::VectorXd& lambda) const;

 private:
  const PhaseModel* model_;
  Eigen::VectorXd D_, p_, ps_;
  double T_, J_;
  int n_, m_, ng_;
};

class ScaledEvent {
 public:
  // x⁻ belongs to phase e−1 (none at e = 0), x⁺ to phase e (none at the end).
  ScaledEvent(const OcpProblem& problem, int event);
  int num_constraints() const { return nc_; }
  int num_minus() const { return static_cast<int>(Dm_.size()); }
  int num_plus() const { return static_cast<int>(Dp_.size()); }
  // Derivative columns v = (t̃, x̃⁻, x̃⁺, p); Hessian of w φ̃ + ν̃ᵀψ̃.
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                const Eigen::Ref<const Eigen::VectorXd>& x_plus, DerivativeOrder order,
                double cost_weight, const Eigen::VectorXd* nu, EventEvaluation* out) const;

 private:
  const EventModel* model_;
  Eigen::VectorXd Dm_, Dp_, C_, p_, ps_;
  double T_, J_;
  int nc_;
};

}  // namespace libopt
