#pragma once
// The 3-D VLS ascent (problems/vls ascent3d.h) to a circular orbit of a
// given altitude and inclination, on libopt::solve, with the VLS's own
// checks and the reachability evidence; shared by `vls_ascent --model 3d`
// and the `vls_sweep` driver (which passes a neighbour's solution as the
// warm start).
//
// Strategy of one point (every step deterministic, so a sweep's result
// never depends on which process solved what):
//  1. the ascent as requested (--method), from the warm start when it is a
//     solution of the real problem, else from the cold-start guess
//     (initial_guess_3d, along the chosen azimuth branch);
//  2. when that gives no feasible trajectory: the minimum-violation form
//     (the orbit-insertion conditions as a scaled least-squares penalty,
//     libopt::relax_event_constraints), direct, warm-started like step 1
//     (or from the warm start when it is a minimum-violation solution);
//     a closest state that misses the orbit by more than kUnreachableMiss
//     (scaled) is the evidence that the orbit is unreachable;
//  3. a closest state on the orbit means the target is reachable: the
//     ascent again, from the minimum-violation solution;
//  4. still nothing and step 1 was warm: the ascent from the cold start.
#include <cstdint>
#include <string>
#include <vector>

#include "ascent_solver.h"
#include "libopt/guess.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"
#include "libopt/status.h"
#include "libopt/trajectory.h"
#include "libopt/verify.h"

namespace vls_ascent {

// Target and launch of a 3-D ascent.
struct Mission3d {
  double inclination_rad = 0.0;
  double target_radius_m = 0.0;
  libopt::vls::PadVelocity pad_velocity = libopt::vls::PadVelocity::kEarthRotation;
  libopt::vls::AzimuthBranch branch = libopt::vls::AzimuthBranch::kNorthward;
};

// A closest state that misses any insertion condition by more than this
// (scaled: 1 km in radius, 1 m/s in radial velocity and speed, and in the
// inclination condition v_c·Δcos i = 1 m/s, i.e. 0.19° at i = 2.3°, 0.015°
// at 30°) is evidence of an unreachable orbit.
// The penalty form's own offset for a reachable target is O(w) = 1e-4
// (libopt/relaxation.h), ten times below.
inline constexpr double kUnreachableMiss = 1e-3;

// Where a 3-D final state is relative to the target orbit.
struct OrbitMiss {
  double radius_m = 0.0;              // |r| − R
  double radial_velocity_mps = 0.0;   // r·v/|r|
  double speed_mps = 0.0;             // |v| − v_c
  double inclination_deg = 0.0;       // achieved − target
  double scaled_max = 0.0;            // max |ψ̃| of the insertion conditions
};
OrbitMiss orbit_miss(const libopt::vls::Configuration& c, const Mission3d& mission, const Eigen::VectorXd& x);

struct Verification3d {
  double boundary_residual_max = 0.0;      // scaled, max |ψ̃| at the events
  double hamiltonian_max_abs = 0.0;        // max |H̃| (NaN where no costates)
  double min_hamiltonian_curvature = 0.0;  // min eigenvalue of H̃_uu
  OrbitMiss resimulation;                  // the re-simulated end state against the orbit
  double inclination_deg = 0.0;            // achieved by the trajectory's end state
  double last_stage_propellant_used_kg = 0.0;
  double last_stage_propellant_kg = 0.0;
  double max_dynamic_pressure_pa = 0.0;    // points and dense re-simulation
  std::vector<libopt::VerificationCheck> checks;  // libopt::verify's
  bool passed = false;
  std::string failures;
};

struct Closest3d {
  bool converged = false;
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  double time_s = 0.0, mass_kg = 0.0, radius_m = 0.0, speed_mps = 0.0, inclination_deg = 0.0;
  OrbitMiss miss;
};

// The solution a later solve starts from: a trajectory of the ascent
// itself, or of its minimum-violation form (relaxed).
struct WarmStart3d {
  libopt::Guess guess;
  bool relaxed = false;
};

struct Ascent3dResult {
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  std::string strategy;       // the steps taken, in words
  std::string method;         // path of the returned trajectory ("direct", "collocation", ...)
  bool warm_started = false;  // the trajectory descends from the warm start
  libopt::vls::Configuration config;  // mission.target_radius_m set to the target
  Mission3d mission;
  libopt::OcpTrajectory trajectory;   // empty when unreachable or failed
  Verification3d verification;
  double launch_azimuth_deg = 0.0;    // relative to the rotating Earth, from north
  bool unreachable = false;
  std::string evidence;
  Closest3d closest;
  // What the next solve of a sweep starts from: this result's trajectory,
  // or the closest state's when unreachable (empty guess when failed).
  WarmStart3d solution;
  int iterations = 0;
  Evaluations evaluations;
  int solves = 0;             // libopt::solve calls
  double wall_time_s = 0.0;
};

// `options` as for the planar solve (method, tolerances, problem options;
// shooting_segments and threads for "shooting"). `warm` may be null.
// Throws std::invalid_argument for an inclination the pad cannot reach or
// a target below the pad.
Ascent3dResult solve_ascent_3d(const libopt::vls::Configuration& config, const Mission3d& mission,
                               const SolveOptions& options, const WarmStart3d* warm = nullptr);

}  // namespace vls_ascent
