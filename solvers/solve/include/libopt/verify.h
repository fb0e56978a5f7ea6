#pragma once
// Verification of a solution of an OcpProblem, independent of the solver
// that produced it:
//  - event constraints ψ̃_e at the trajectory's event states (scaled units);
//  - path constraints g̃ ≤ tol and state/control bounds at every point;
//  - Hamiltonian conditions, phase by phase, where the trajectory has
//    costates: H̃ constant in an autonomous phase (spread), and at every
//    free event time the transversality value H̃(t⁻) − H̃(t⁺) + ∂Φ̃/∂t̃ = 0;
//    a phase between fixed event times may have any constant H̃;
//  - unit-norm control groups (PhaseOptions::unit_vector_controls):
//    "unit_vectors", | |u_g| − 1 | ≤ bound at every point;
//  - Legendre–Clebsch: H̃_uu positive definite on controls off their bounds
//    (for unit-norm groups: the Lagrangian's Hessian on the tangent space
//    of the sphere, PhaseTrajectory::Huu_min as the indirect path computes it);
//  - re-simulation: the controls (C¹ cubic interpolation of the trajectory's
//    points, angles unwrapped) are flown through every phase with CVODES at
//    tight tolerance from the trajectory's initial state, through every
//    event's jump (x⁺ from the event's constraints given x⁻, in the
//    least-squares sense), and the re-simulated end state of each phase is
//    compared with the trajectory's (scaled by the state scale); path constraints
//    are checked again on the dense re-simulated trajectory;
//  - free static parameters (ParameterKind::kFree, values from
//    OcpTrajectory::parameters): "parameter_bounds", each within its
//    [lower, upper] (the indirect path does not enforce them: a solution
//    that leaves them fails here, and the detail says the bound is active);
//    and "parameter_stationarity", where the trajectory has costates:
//      r_j = (s_j / J) |Σ_e ∂Φ_e/∂p_j + Σ_k ∫_k ∂H/∂p_j dt|
//    (physical Φ_e = φ_e + ν_eᵀψ_e with OcpTrajectory::nu, H = L + λᵀf;
//    in the scaled units of libopt/scaling.h), the integral by piecewise-
//    quadratic quadrature over the trajectory's points. A parameter at a
//    bound only needs the sign that keeps it there (r = the part of the
//    derivative pointing into the interval). Threshold parameter_stationarity
//    on an indirect solution; on a direct one (costates estimated from the
//    NLP multipliers, no H: PhaseTrajectory::H NaN) the looser
//    parameter_stationarity_direct.
//
// Thresholds (VerifyTolerances) are in the solver's scaled units unless
// said otherwise; the defaults are those of a converged solution in the
// toolkit's conventions (boundary 1e-8, H spread 1e-6).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/ocp.h"
#include "libopt/trajectory.h"

namespace libopt {

struct VerifyTolerances {
  double event_residual = 1e-8;          // max |ψ̃| (scaled)
  double hamiltonian_spread = 1e-6;      // max − min of H̃ in an autonomous phase
  double transversality = 1e-6;          // |H̃(t⁻) − H̃(t⁺) + ∂Φ̃/∂t̃| at free event times
  double min_curvature = 0.0;            // H̃_uu's smallest eigenvalue must exceed this
  double path_constraint = 1e-6;         // max g̃ at the points (scaled g)
  double bound = 1e-8;                   // bound violation, relative to 1 + |bound|
  // Re-simulation: max over phase ends and states of the error divided by
  // the state scale (VLS: 1e-4 of 1e6 m and 1e3 m/s is 100 m, 0.1 m/s).
  double resimulation = 1e-4;
  double resimulation_rtol = 1e-11, resimulation_atol = 1e-10;  // CVODES, scaled states
  // Path constraints on the dense re-simulation: g (scaled) at most this.
  double resimulated_path_constraint = 1e-3;
  int resimulation_points_per_phase = 400;
  double parameter_stationarity = 1e-6;         // indirect solutions (scaled)
  // Direct costate estimates (scaled): vls-4stage free staging on the
  // default mesh measures 1.1e-4 (dJ/dp1 ≈ 4e-6 kg/kg) at a converged NLP.
  double parameter_stationarity_direct = 1e-3;
  bool check_hamiltonian = true;         // false: skip H checks (e.g. direct costates)
  bool check_resimulation = true;
  bool validate(std::string* why) const;
};

struct VerificationCheck {
  std::string name;     // "event_residual", "hamiltonian_spread[phase 1]", "resimulation", ...
  double value = 0.0;
  double threshold = 0.0;
  bool passed = false;
  std::string detail;   // where the worst value occurs, in words
};

struct Verification {
  bool passed = false;
  std::vector<VerificationCheck> checks;
  // Re-simulated state at each phase end (physical), and the dense
  // re-simulated trajectory (states only; controls interpolated).
  std::vector<Eigen::VectorXd> resimulated_end_states;
  std::vector<PhaseTrajectory> resimulated;
  // "name value > threshold (detail); ..." of every failed check.
  std::string failures() const;
  const VerificationCheck* find(const std::string& name) const;
};

Verification verify(const OcpProblem& problem, const OcpTrajectory& trajectory,
                    const VerifyTolerances& tolerances = {});

// dJ/dp_i of every static parameter i (physical units, fixed ones too)
// from a trajectory with costates and ν: Σ_e ∂Φ_e/∂p_i + Σ_k ∫_k ∂H/∂p_i dt
// with Φ_e = φ_e + ν_eᵀψ_e, H = L + λᵀf, the integral by the quadrature of
// "parameter_stationarity" (the statement's parameter values with the
// trajectory's free ones). At an optimum in the other variables it is the
// sensitivity of the optimal cost to p_i (a fixed parameter's trade-off, a
// free one's bound multiplier). False (dJ untouched) when the trajectory has
// no costates or ν.
bool parameter_gradient(const OcpProblem& problem, const OcpTrajectory& trajectory, Eigen::VectorXd* dJ);

// Path constraints g at every point of the trajectory (fills
// PhaseTrajectory::g), and H̃, H̃_uu where the trajectory has costates but
// no H (direct solutions).
void evaluate_along(const OcpProblem& problem, OcpTrajectory* trajectory);

}  // namespace libopt
