#pragma once
// Solving the VLS ascent with no person in the loop, and verifying the
// optimum, on the one-call libopt::solve (cold start, continuation along
// the aerodynamic scale, handoff, verification with re-simulation are the
// library's). What stays here is the VLS's own:
//  1. --method collocation / shooting: the indirect optimum from the
//     problem's cold-start guess (libopt::solve, kCollocation); shooting
//     converges again from it;
//  2. --method direct / direct+indirect: libopt::solve's direct path, and
//     its handoff to collocation;
//  3. the VLS checks beside libopt::verify's: last-stage propellant, peak
//     dynamic pressure (nodes and dense re-simulation);
//  4. a dynamic-pressure cap is checked before the capped solve: a
//     minimum-violation solve (seconds) gives the smallest peak q the
//     vehicle can fly; above the cap the status is kInfeasible (exit 3)
//     with that evidence, and the capped solve is not attempted;
//  5. when the optimum burns more last-stage propellant than the vehicle
//     has (or there is none), the target is unreachable: the evidence is
//     the Δv budget, the propellant the minimum-propellant trajectory needs
//     (continuation in the last stage's mass flow), and the closest
//     reachable final state from a minimum-violation solve (direct).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "libopt/trajectory.h"
#include "libopt/verify.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/status.h"

namespace vls_ascent {

struct SolveOptions {
  std::string method = "collocation";   // "collocation" | "shooting" | "direct" | "direct+indirect"
  // Collocation defect. 1e-6 meets every check of a converged solution
  // with a margin of 10-20 (thesis: max |H| 3e-9, re-simulation 0.3 m and
  // 0.005 m/s against 100 m and 0.1 m/s) on half the mesh of 1e-7.
  double residual_tolerance = 1e-6;
  int guess_nodes = 11;                 // per phase
  int shooting_segments = 8;            // per phase
  int threads = 1;                      // shooting, collocation and the direct solves' evaluations
  // Ipopt iterations per mesh of the direct path (DirectOptions's default);
  // a sweep caps it so that an unreachable point fails in seconds (the
  // minimum-violation solve then gives the evidence).
  int direct_max_iterations = 3000;
  libopt::vls::AscentOptions problem;
  // Progress lines (continuation steps, stages of the strategy).
  std::function<void(const std::string&)> progress;
};

struct Verification {
  double boundary_residual_max = 0.0;  // scaled, max |ψ̃| at the events
  double hamiltonian_max_abs = 0.0;    // max |H̃| along the trajectory
  double min_hamiltonian_curvature = 0.0;  // min H̃_ββ
  double resimulation_error_r_m = 0.0;
  double resimulation_error_u_mps = 0.0;
  double resimulation_error_v_mps = 0.0;
  double last_stage_propellant_used_kg = 0.0;
  double last_stage_propellant_kg = 0.0;
  double max_dynamic_pressure_pa = 0.0;
  bool passed = false;
  std::string failures;  // what did not pass
  std::vector<libopt::VerificationCheck> checks;  // libopt::verify's, each with value and threshold
};

struct Reachability {
  bool unreachable = false;
  libopt::vls::DeltaVBudget budget;
  double propellant_needed_kg = 0.0;    // by the minimum-propellant trajectory
  double propellant_available_kg = 0.0;
  std::string evidence;                 // one paragraph
  // Closest reachable final state: the minimum-violation solve (final
  // conditions as a scaled least-squares penalty, direct transcription).
  bool closest_converged = false;
  libopt::Status closest_status = libopt::Status::kSolverFailure;
  std::string closest_message;          // the direct solver's, when it did not converge
  double closest_time_s = 0.0, closest_mass_kg = 0.0;
  double closest_r_m = 0.0, closest_u_mps = 0.0, closest_v_mps = 0.0;
  double miss_r_m = 0.0, miss_u_mps = 0.0, miss_v_mps = 0.0;
};

// A dynamic-pressure cap the vehicle cannot fly: the minimum-violation
// solve (libopt::relax_path_constraints: q/q_max − 1 ≤ s for a free s ≥ 0,
// s minimised; direct transcription) gives the smallest peak it can fly.
struct CapFeasibility {
  bool checked = false;      // the minimum-violation solve ran
  bool infeasible = false;   // its smallest peak exceeds the cap
  double cap_pa = 0.0;
  double min_peak_pa = 0.0;        // q_max (1 + s) at the minimum-violation optimum
  double min_peak_dense_pa = 0.0;  // its peak on the dense re-simulation of the control
  double final_time_s = 0.0, final_mass_kg = 0.0;  // of that trajectory
  libopt::Status status = libopt::Status::kSolverFailure;  // of the minimum-violation solve
  std::string message;
  std::string evidence;      // one paragraph
};

// Problem-function evaluations over every solve of one solve_ascent call,
// as the back-ends count them: rhs = pointwise MPBVP right-hand sides
// (collocation, shooting) or whole NLP constraint evaluations (direct);
// jacobian = Newton-system Jacobians (collocation, shooting) or NLP
// constraint Jacobians (direct).
struct Evaluations {
  std::int64_t rhs = 0;
  std::int64_t jacobian = 0;
  std::int64_t hessian = 0;  // Lagrangian Hessians of the direct solves (Ipopt)
};

struct AscentResult {
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  std::string strategy;                 // how the optimum was reached
  libopt::vls::Configuration config;
  libopt::OcpTrajectory trajectory;
  Verification verification;
  Reachability reachability;
  CapFeasibility cap;                   // status kInfeasible: the evidence
  int iterations = 0;                   // Newton iterations, all stages
  int continuation_steps = 0;           // homotopy and mass-flow steps
  Evaluations evaluations;
  double wall_time_s = 0.0;
};

AscentResult solve_ascent(const libopt::vls::Configuration& config, const SolveOptions& options);

}  // namespace vls_ascent
