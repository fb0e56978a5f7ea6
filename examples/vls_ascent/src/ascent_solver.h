#pragma once
// Solving the VLS ascent with no person in the loop, and verifying the
// optimum. Combines the problem (libopt::vls) with the indirect back-ends:
//  1. the multi-phase statement and a cold-start guess (states only, the
//     costates a constant);
//  2. collocation straight from that guess; if it fails, continuation from
//     the vacuum problem (aerodynamic forces scaled by s = 0 → 1), which the
//     cold start reaches easily; the continuation controls its own step;
//  3. with --method shooting, multiple shooting converges the final
//     solution from the collocation result;
//  4. verification: boundary residual, H ≡ 0, H_ββ > 0, re-simulation of
//     the control with CVODES, last-stage propellant;
//  5. when the optimum burns more last-stage propellant than the vehicle
//     has, the target is unreachable: the evidence is the Δv budget, the
//     propellant the minimum-propellant trajectory needs, and the closest
//     reachable final state from a minimum-violation solve (direct).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "libopt/indirect.h"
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
  int threads = 1;                      // shooting
  libopt::vls::AscentOptions problem;
  // Progress lines (continuation steps, stages of the strategy).
  std::function<void(const std::string&)> progress;
};

struct Verification {
  double boundary_residual_max = 0.0;  // scaled, max |g|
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
  libopt::MpbvpSolution solution;
  libopt::OcpTrajectory trajectory;
  Verification verification;
  Reachability reachability;
  int iterations = 0;                   // Newton iterations, all stages
  int continuation_steps = 0;
  Evaluations evaluations;
  double wall_time_s = 0.0;
};

AscentResult solve_ascent(const libopt::vls::Configuration& config, const SolveOptions& options);

}  // namespace vls_ascent
