#pragma once
// The indirect path: from an OcpProblem statement alone, generate the
// necessary conditions of the minimum principle as an MPBVP.
//
// Per phase, y = (x̃, λ̃) in scaled variables (see scaling.h) and
//   H̃ = L̃ + λ̃ᵀ f̃,   x̃' = f̃,   λ̃' = −∂H̃/∂x̃,   u* = argmin_{u admissible} H̃,
// on τ ∈ [0, 1] with t̃ = t̃_k + τ (t̃_{k+1} − t̃_k). At each event e, with
// Φ_e = φ̃_e + ν̃_eᵀ ψ̃_e and the multipliers ν̃_e as unknowns:
//   ψ̃_e = 0,
//   λ̃(t_e⁻) − ∂Φ_e/∂x̃⁻ = 0                  (e > 0: transversality / jump)
//   λ̃(t_e⁺) + ∂Φ_e/∂x̃⁺ = 0                  (e < N)
//   H̃(t_e⁻) − H̃(t_e⁺) + ∂Φ_e/∂t̃_e = 0        (if t_e is free)
// with H̃(t_0⁻) = H̃(t_N⁺) = 0. The Jacobians are exact: second derivatives
// come from AD and du*/d(x, λ, t) from the implicit-function theorem
// (−H_uu⁻¹ H_u(x,λ,t) on free controls, zero on controls at a bound).
// Unit-norm control groups (PhaseOptions::unit_vector_controls) minimise
// H̃ over their sphere |u_g| = 1: u_g = −b/|b| when H̃ = bᵀu_g + … is affine
// in the group, Newton on the sphere otherwise; du*/dz comes from the
// stationarity conditions of H̃ + μ_g(|u_g|² − 1) (see ControlSolution).
// A control on which H̃ is affine (bang–bang) is at the bound the sign of
// the switching function H̃_u picks; on a singular arc (H̃_u ≡ 0) the
// pointwise minimum does not determine it and the control solve reports
// ControlStatus::kIndependent (libopt/arc_structure.h classifies the arcs
// of a solved trajectory).
//
// Parameters P = [free event times (scaled, in event order); ν̃_0; …; ν̃_N;
//                 p̃ free static parameters (scaled, p̃ = p / scale)].
//
// Free static parameters (ParameterKind::kFree). Their first-order
// condition, from the variation of J + ∫ λᵀ(f − x') dt in p, is
//   Σ_e ∂Φ_e/∂p̃ + Σ_k ∫_k ∂H̃/∂p̃ dt̃ = 0.
// It is written with parameter costates λ̃_p (one per free parameter and
// phase, no quadrature states needed beside them): per phase
//   λ̃_p' = −∂H̃/∂p̃,
// and at every event, like the state costates' jumps,
//   λ̃_p(t_e⁻) − λ̃_p(t_e⁺) − ∂Φ_e/∂p̃ = 0,   λ̃_p(t_0⁻) = λ̃_p(t_N⁺) = 0.
// Summed over the events they telescope, with ∫_k ∂H̃/∂p̃ dt̃ =
// λ̃_p(t_k⁺) − λ̃_p(t_{k+1}⁻), into exactly the condition above; λ̃_p(t) is
// the sensitivity of the cost-to-go to p̃ (as λ̃ is to x̃).
// The count matches: (N+1)·q conditions for N·q costate components and q
// parameters. H̃ and the optimal control depend on p̃ (du*/dp̃ from the
// implicit-function theorem like the other derivatives); every rhs and
// boundary derivative includes the ∂/∂p̃ terms.
// Per phase y = (x̃, λ̃_p, λ̃): the parameter costates sit between the
// states and their costates, so y.head(n) = x̃ and y.tail(n) = λ̃ in every
// phase whether or not the problem has free parameters.
// Bounds on free parameters are not enforced here (the conditions above
// are those of an interior optimum): verify() checks them, so a solution
// that leaves the bounds fails verification (an active bound needs the
// direct path, or the parameter fixed at the bound).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/mpbvp.h"
#include "libopt/ocp.h"
#include "libopt/scaling.h"
#include "libopt/trajectory.h"

namespace libopt {

struct ControlSolveOptions {
  int max_iterations = 40;
  // Newton stops when the step is below step_tolerance·(1 + |u|).
  double step_tolerance = 1e-14;
  // Angle controls: points sampled on the circle when Newton from the
  // start point fails or ends on a maximum.
  int circle_samples = 36;
  // Smallest eigenvalue of H_uu (free controls) accepted as a minimum.
  double min_curvature = 0.0;
  // A control is flat at u when |H̃_u| and every entry of its row of H̃_uu
  // are at most this (scaled Hamiltonian units: H̃ is a cost rate of order
  // one in a well-scaled problem). H̃ is then compared at the control's
  // bounds (u ± max(1, |u|) on an unbounded side): a lower value there
  // moves the control to it; equal values everywhere mean H̃ does not
  // depend on the control (ControlStatus::kIndependent).
  double flat_tolerance = 1e-12;
};

// A control prescribed as a function of the state and costate, replacing
// the minimisation of H̃ in one phase: the arcs of a multi-arc formulation
// (libopt/multi_arc.h) prescribe a control on its bound, or the singular
// control solved from the switching function's derivatives. The MPBVP's
// Jacobians use its derivatives, exactly as they use du*/dz of the
// minimisation elsewhere.
class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  // u at (t̃, x̃, λ̃) of the phase (scaled variables) and, when `du` is set,
  // du/d(x̃, λ̃, t̃) (controls × (2 n + 1)). False with a message on failure.
  virtual bool evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                        Eigen::VectorXd& u, Eigen::MatrixXd* du, std::string* error) const = 0;
  // For reports: "upper bound", "singular", ...
  virtual std::string name() const = 0;
};

struct IndirectOptions {
  ControlSolveOptions control;
  // Per phase (empty, or null entries: the minimum of H̃). Phases with a law
  // may not be combined with free static parameters.
  std::vector<std::shared_ptr<const ControlLaw>> control_laws;
};

// Outcome of the control solve at one point.
enum class ControlStatus {
  kSolved,        // u* minimises H̃ over the admissible box
  kNotFinite,     // dynamics or running cost returned NaN/Inf
  kNotConverged,  // H_u = 0 (or a bound) not reached within max_iterations
  kNotMinimum,    // converged, but H_uu on the free controls is not positive definite
  kIndependent,   // H̃ does not depend on a control here (H_u = H_uu = 0 and the
                  // same value at its bounds): the minimum principle leaves it
                  // undetermined (singular point or zero costates); for a
                  // unit-norm group, H̃ = bᵀu_g + … with b = 0: its direction
                  // is undetermined (`control` is the group's first control)
  kUnbounded,     // H̃ is affine in a control without a bound in its descent
                  // direction: H̃ has no minimum
};
// snake_case name ("solved", "not_finite", ...).
std::string to_string(ControlStatus status);

// H̃ minimised over the admissible controls at one point (scaled variables).
// Controls on which H̃ is affine (bang controls) are found at the bound
// chosen by the sign of the switching function H̃_u, exactly.
struct ControlSolution {
  bool ok = false;             // status == kSolved
  ControlStatus status = ControlStatus::kNotConverged;
  int control = -1;            // the control kIndependent / kUnbounded refer to
  std::string error;           // what went wrong, naming the control
  Eigen::VectorXd u;           // also filled on failure (an independent control
                               // keeps its start value)
  double H = 0.0;
  Eigen::MatrixXd Huu;         // at u
  std::vector<bool> at_bound;  // control i held at a bound
  int iterations = 0;
  // Phases with unit-norm groups (PhaseOptions::unit_vector_controls) only;
  // empty otherwise. `tangent` (m × r, orthonormal columns) spans the
  // directions u* can move in: the free ungrouped controls' unit vectors and
  // each group's tangent space of its sphere at u*_g. `reduced_hessian`
  // (r × r) is Zᵀ (H̃_uu − Σ_g (u_gᵀ H̃_u,g) I_g) Z: the Hessian of the
  // Lagrangian H̃ + Σ_g μ_g (|u_g|² − 1) on that space (2μ_g = −u_gᵀ H̃_u,g).
  // Its smallest eigenvalue is the Legendre–Clebsch value, and the implicit
  // function theorem on the constrained stationarity conditions gives
  // du*/dz = −Z R⁻¹ Zᵀ H̃_uz (z = x̃, λ̃, t̃, p̃).
  Eigen::MatrixXd tangent;
  Eigen::MatrixXd reduced_hessian;
};

// Initial guess per phase: states in physical units and a constant scaled
// costate λ̃ (empty: zeros).
struct PhaseGuess : StateGuess {
  Eigen::VectorXd lambda;
};

class IndirectMpbvp final : public Mpbvp {
 public:
  // Validates `problem` (throws std::invalid_argument with its message when
  // invalid) and generates the MPBVP. Keeps its own copy of the statement
  // (cheap: the phase and event models are shared and immutable).
  explicit IndirectMpbvp(OcpProblem problem, IndirectOptions options = {});

  int num_phases() const override { return problem_.num_phases(); }
  int dimension(int phase) const override {
    return 2 * problem_.num_states(phase) + num_free_parameters();
  }
  int num_parameters() const override { return num_parameters_; }
  bool rhs(int phase, double tau, const Eigen::Ref<const Eigen::VectorXd>& y,
           const Eigen::VectorXd& parameters, Eigen::VectorXd& F, Eigen::MatrixXd* dF_dy,
           Eigen::MatrixXd* dF_dp, std::string* error) const override;
  bool boundary(const std::vector<Eigen::VectorXd>& y_start,
                const std::vector<Eigen::VectorXd>& y_end, const Eigen::VectorXd& parameters,
                Eigen::VectorXd& g, BoundaryJacobian* jacobian,
                std::string* error) const override;
  std::string residual_name(int row) const override;
  std::string parameter_name(int index) const override;
  std::string component_name(int phase, int i) const override;

  // Layout of P.
  int time_parameter(int event) const { return time_index_[event]; }  // −1: fixed
  int multiplier_offset(int event) const { return nu_offset_[event]; }
  // Free static parameters: their count, and the index in P of the j-th
  // (scaled p̃_j, OcpProblem::free_parameters() order).
  int num_free_parameters() const { return static_cast<int>(free_.size()); }
  int free_parameter_index(int j) const { return param_offset_ + j; }
  // Every static parameter of the statement (physical) given P.
  Eigen::VectorXd parameters(const Eigen::VectorXd& P) const;
  // Scaled time of `event` given P.
  double scaled_event_time(int event, const Eigen::VectorXd& parameters) const;

  // Minimises H̃ at one point of phase k (scaled variables); in a phase
  // with a ControlLaw, the law's control (every control counted at_bound:
  // no H̃_uu condition applies to it).
  ControlSolution solve_control(int phase, double t, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& lambda) const;
  // The phase's control law, or null.
  const ControlLaw* control_law(int phase) const;
  const IndirectOptions& options() const { return options_; }

  // Builds an MPBVP guess from physical state guesses, constant scaled
  // costate guesses, event-time guesses from the problem and ν̃ = 0.
  MpbvpSolution make_guess(const std::vector<PhaseGuess>& phases) const;
  // Physical trajectory (controls, H̃) of an MPBVP solution on its mesh.
  OcpTrajectory trajectory(const MpbvpSolution& solution) const;

  const OcpProblem& problem() const { return problem_; }
  const ScaledPhase& scaled_phase(int k) const { return phases_[k]; }

 private:
  struct Row {
    int event;
    std::string what;
  };
  // Phase-k Hamiltonian, its gradient in (x̃, λ̃, t̃) and f̃ at the optimal control.
  // dH_dp: ∂H̃/∂p̃ of the free parameters (envelope theorem).
  // The law's control at one point as a ControlSolution (du: its derivatives).
  ControlSolution law_control(int phase, double t, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& lambda, Eigen::MatrixXd* du) const;
  bool hamiltonian_at(int phase, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                      double* H, Eigen::RowVectorXd* dH_dx, Eigen::VectorXd* f, double* dH_dt,
                      Eigen::RowVectorXd* dH_dp, std::string* error) const;

  OcpProblem problem_;
  IndirectOptions options_;
  std::vector<ScaledPhase> phases_;
  std::vector<ScaledEvent> events_;
  std::vector<int> time_index_, nu_offset_;
  std::vector<int> free_;  // indices of the free parameters among p
  int param_offset_ = 0;
  int num_parameters_ = 0;
  std::vector<Row> rows_;
};

}  // namespace libopt
