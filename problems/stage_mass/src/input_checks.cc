// Input checks of the two problem statements. Every message names the stage
// and the value and says what to change.
#include <cmath>
#include <string>

#include "format.h"
#include "libopt/problems/stage_mass/rocket_equation.h"
#include "libopt/problems/stage_mass/staging_problem.h"
#include "libopt/problems/stage_mass/tradeoff.h"

namespace libopt {
namespace stage_mass {
namespace {

using detail::fixed;
using detail::num;

std::string stage_name(std::size_t k) { return "stage " + std::to_string(k); }

// Common checks of a per-stage exhaust velocity.
std::string exhaust_velocity_error(std::size_t k, double v) {
  if (!std::isfinite(v)) {
    return stage_name(k) + ": exhaust velocity is " + num(v) +
           "; give a finite value in m/s";
  }
  if (!(v > 0)) {
    return stage_name(k) + ": exhaust velocity must be positive (got " + num(v) + " m/s)";
  }
  return "";
}

}  // namespace

std::string stage_masses_error(const StageMasses& vehicle) {
  const std::size_t n = vehicle.exhaust_velocity_mps.size();
  if (n == 0) return "the vehicle has no stages: give at least one stage";
  if (vehicle.structure_kg.size() != n || vehicle.propellant_kg.size() != n) {
    return "the vehicle has " + std::to_string(n) + " exhaust velocities, " +
           std::to_string(vehicle.structure_kg.size()) + " structure masses and " +
           std::to_string(vehicle.propellant_kg.size()) +
           " propellant masses: give one of each per stage";
  }
  if (!std::isfinite(vehicle.payload_kg) || !(vehicle.payload_kg > 0)) {
    return "payload mass must be positive and finite (got " + num(vehicle.payload_kg) + " kg)";
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::string v = exhaust_velocity_error(k, vehicle.exhaust_velocity_mps[k]);
    if (!v.empty()) return v;
    const double ms = vehicle.structure_kg[k], mp = vehicle.propellant_kg[k];
    if (!std::isfinite(ms) || ms < 0) {
      return stage_name(k) + ": structure mass must be finite and not negative (got " +
             num(ms) + " kg)";
    }
    if (!std::isfinite(mp) || !(mp > 0)) {
      return stage_name(k) + ": propellant mass must be positive and finite (got " +
             num(mp) + " kg); a stage without propellant gives no delta-v";
    }
  }
  return "";
}

ProblemCheck check_staging_problem(const StagingProblem& problem) {
  ProblemCheck check;
  auto fail = [&check](const std::string& message) {
    check.status = Status::kInvalidInput;
    check.message = message;
    return check;
  };
  const std::size_t n = problem.exhaust_velocity_mps.size();
  if (n == 0 && problem.structural_ratio.empty()) {
    return fail("no stages: give at least one stage (an exhaust velocity and a structural ratio)");
  }
  if (problem.structural_ratio.size() != n) {
    return fail("exhaust_velocity_mps has " + std::to_string(n) + " entries but structural_ratio has " +
                std::to_string(problem.structural_ratio.size()) + ": give one of each per stage");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::string v = exhaust_velocity_error(k, problem.exhaust_velocity_mps[k]);
    if (!v.empty()) return fail(v);
    const double sigma = problem.structural_ratio[k];
    if (!std::isfinite(sigma)) {
      return fail(stage_name(k) + ": structural ratio is " + num(sigma) +
                  "; give a finite value strictly between 0 and 1");
    }
    if (sigma >= 1) {
      return fail(stage_name(k) + ": structural ratio " + num(sigma) +
                  " must be below 1 (at 1 the stage is all structure and gives no delta-v)");
    }
    if (sigma <= 0) {
      return fail(stage_name(k) + ": structural ratio " + num(sigma) +
                  " must be above 0 (every stage has some structure; 0 would allow "
                  "unbounded delta-v)");
    }
  }
  if (!std::isfinite(problem.delta_v_mps)) {
    return fail("required delta-v is " + num(problem.delta_v_mps) + "; give a finite value in m/s");
  }
  if (!(problem.delta_v_mps > 0)) {
    return fail("required delta-v must be positive (got " + num(problem.delta_v_mps) + " m/s)");
  }
  if (!std::isfinite(problem.payload_kg) || !(problem.payload_kg > 0)) {
    return fail("payload mass must be positive and finite (got " + num(problem.payload_kg) + " kg)");
  }
  // λ_k → 0 for every stage: −Σ v_e,k ln σ_k (not max_delta_v_mps(), which checks via us).
  check.max_delta_v_mps = 0;
  for (std::size_t k = 0; k < n; ++k) {
    check.max_delta_v_mps += stage_delta_v(problem.exhaust_velocity_mps[k], problem.structural_ratio[k]);
  }
  if (problem.delta_v_mps >= check.max_delta_v_mps) {
    check.status = Status::kUnreachable;
    check.message = "required delta-v " + fixed(problem.delta_v_mps) + " m/s is not reachable: " +
                    "these stages give at most " + fixed(check.max_delta_v_mps) +
                    " m/s, and only with an infinitely heavy vehicle; lower the delta-v, "
                    "add a stage, or use stages with lower structural ratio or higher exhaust "
                    "velocity";
  }
  return check;
}

}  // namespace stage_mass
}  // namespace libopt
