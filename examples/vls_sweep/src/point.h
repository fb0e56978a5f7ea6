#pragma once
// One grid point of the sweep: its solve (vls_ascent's 3-D strategy,
// warm-started from the fixed neighbour's solution) and its record.
//
// Determinism: a point's record depends only on the sweep settings, the
// point and its parent's stored solution text (a libopt::Guess as JSON,
// libopt/solve_json.h, which round-trips every double exactly). The
// solution always goes through that text, also within one process, so a
// point solved after a resume, on another rank or in another run gets the
// same bits. Only `rank` and `wall_time_s` differ between runs.
#include <string>

#include <nlohmann/json.hpp>

#include "ascent3d_solver.h"
#include "grid.h"

namespace vls_sweep {

struct SweepSettings {
  std::string config_name = "vls-4stage";
  libopt::vls::Configuration config;
  vls_ascent::SolveOptions solve;   // method, tolerances (progress unused)
  libopt::vls::PadVelocity pad_velocity = libopt::vls::PadVelocity::kEarthRotation;
  libopt::vls::AzimuthBranch branch = libopt::vls::AzimuthBranch::kNorthward;
  Grid grid;
  // What a checkpoint must match to be resumed: every input of a solve.
  nlohmann::json identity() const;
};

// What a point's solve starts from: its parent's stored solution.
struct ParentSolution {
  int index = -1;           // −1: none (root, or the parent failed): cold start
  std::string status;       // the parent's status
  std::string guess_json;   // libopt::to_json(Guess); empty when none
  bool relaxed = false;     // a minimum-violation solution (parent unreachable)
};

struct PointRecord {
  int index = 0;
  double altitude_km = 0.0, inclination_deg = 0.0;
  // "converged" (verified optimum), "unverified", "unreachable" or
  // "failed" (no feasible ascent; the message says why).
  std::string status = "failed";
  bool verified = false;
  std::string start;        // "cold", "warm:<p>", "warm-relaxed:<p>" (the warm start offered)
  bool warm_used = false;   // the returned solution descends from the warm start
  std::string method;       // path of the solution ("direct", "collocation", ...)
  double final_mass_kg = NAN, margin_kg = NAN, final_time_s = NAN;
  double launch_azimuth_deg = NAN, inclination_achieved_deg = NAN;
  double resim_radius_m = NAN, resim_speed_mps = NAN;   // re-simulation against the orbit
  double hamiltonian_max_abs = NAN;
  double closest_miss_radius_m = NAN, closest_miss_speed_mps = NAN, closest_miss_inclination_deg = NAN;
  double closest_mass_kg = NAN;
  int iterations = 0, solves = 0;
  std::string message;
  // Not deterministic: where and how long.
  int rank = 0;
  double wall_time_s = 0.0;

  nlohmann::json to_json() const;
  static PointRecord from_json(const nlohmann::json& j);  // throws std::invalid_argument
};

struct PointOutcome {
  PointRecord record;
  std::string guess_json;   // the solution for the children (empty: none)
  bool relaxed = false;
};

// Solves point p. Never throws for a solver failure: it is recorded.
PointOutcome solve_point(const SweepSettings& settings, int p, const ParentSolution& parent, int rank);

}  // namespace vls_sweep
