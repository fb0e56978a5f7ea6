#pragma once
// vls_ascent --optimize-staging: the propellant masses of stages 1..S−1
// optimised with the trajectory in the loop (vls::AscentOptions::
// free_staging, docs/staging.md), on both paths:
//  1. direct (Ipopt) from the nominal optimum: the split as NLP variables;
//  2. indirect (collocation) from the direct solution, a parameter at an
//     active bound held there by libopt::solve; when the coast before the
//     last stage has collapsed to zero length (an active bound on its
//     duration, which the indirect conditions do not enforce) the indirect
//     statement is the same vehicle without the coast phase;
//  3. ∂margin/∂p_k from the costates (libopt::parameter_gradient) at the
//     nominal and the optimal designs;
//  4. the idealised (rocket-equation) design at the nominal trajectory's
//     ideal Δv, and its margin when flown by the trajectory optimiser; when
//     no feasible ascent is found, the closest reachable state
//     (libopt::closest_reachable) says whether the orbit is out of reach;
//  5. the margin along the straight path from nominal to optimal split.
#include <string>
#include <vector>

#include "ascent_solver.h"
#include "idealised_staging.h"
#include "libopt/solve.h"

namespace vls_ascent {

struct StagingPathPoint {
  double s = 0.0;                      // 0 nominal, 1 optimal
  std::vector<double> propellant_kg;   // p1..p(S−1)
  double margin_kg = 0.0;              // flown (direct, split fixed)
  double idealised_margin_kg = 0.0;    // the rocket equation's at the nominal Δv
  bool verified = false;
};

struct StagingResult {
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  // The optimal design: every stage's propellant and structure (kg).
  std::vector<double> propellant_kg, structure_kg;
  double final_mass_direct_kg = 0.0, final_mass_indirect_kg = 0.0;
  double margin_kg = 0.0;              // indirect m(t_f) − reference dry mass
  double nominal_margin_kg = 0.0;
  double coast_s = 0.0;                // at the optimum (direct)
  bool coast_collapsed = false;
  std::vector<std::string> active_bounds;  // libopt's description of the held parameters
  std::string indirect_statement;      // "as stated" or "without the coast phase"
  // ∂margin/∂p_k (kg per kg of stage-k propellant), k = 1..S−1.
  std::vector<double> dmargin_dp_nominal, dmargin_dp_optimal;
  double nominal_delta_v_mps = 0.0;    // ideal Δv of the nominal optimum as flown
  IdealisedStaging idealised;
  double idealised_flown_margin_kg = 0.0;   // when verified
  bool idealised_flown_verified = false;
  std::string idealised_flown_message;      // the flown solve's (why, when it failed)
  // kConverged (verified ascent), kUnreachable (the closest reachable
  // state misses the orbit: the miss below), or the solves' failure.
  libopt::Status idealised_flown_status = libopt::Status::kSolverFailure;
  bool idealised_closest_solved = false;    // the minimum-violation solve ran and converged
  // Its miss of the orbit: radius (m), radial and tangential speed (m/s);
  // final mass and time of the closest trajectory.
  double idealised_miss_r_m = 0.0, idealised_miss_u_mps = 0.0, idealised_miss_v_mps = 0.0;
  double idealised_closest_mass_kg = 0.0, idealised_closest_time_s = 0.0;
  double idealised_flown_wall_time_s = 0.0;
  std::vector<StagingPathPoint> path;
  libopt::SolveResult direct, indirect;
  double direct_wall_time_s = 0.0, indirect_wall_time_s = 0.0, wall_time_s = 0.0;
};

// `nominal`: the optimum of the configuration as given (solve_ascent).
StagingResult optimise_staging(const libopt::vls::Configuration& config, const SolveOptions& options,
                               const AscentResult& nominal, int path_points = 5);

}  // namespace vls_ascent
