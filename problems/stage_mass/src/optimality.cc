#include "libopt/problems/stage_mass/optimality.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace libopt {
namespace stage_mass {

OptimalityReport check_optimality(const StagingProblem& problem, const std::vector<double>& lambda,
                                  const OptimalityTolerances& tol) {
  OptimalityReport r;
  const std::size_t n = problem.stages();
  if (lambda.size() != n) {
    r.message = "lambda has " + std::to_string(lambda.size()) + " entries for " +
                std::to_string(n) + " stages";
    return r;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!(lambda[k] > 0 && lambda[k] <= 1 + tol.bound)) {
      r.message = "stage " + std::to_string(k) + ": lambda " + detail::num(lambda[k]) +
                  " is outside (0, 1]";
      return r;
    }
  }
  r.delta_v_residual_mps = delta_v_mps(problem, lambda) - problem.delta_v_mps;
  // Multiplier of every free stage from its stationarity condition.
  std::vector<double> mu(n, 0.0);
  double mean = 0;
  int free = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = problem.structural_ratio[k], v = problem.exhaust_velocity_mps[k];
    if (lambda[k] >= 1 - tol.bound) {
      r.active_bounds.push_back(static_cast<int>(k));
      continue;
    }
    mu[k] = (s + (1 - s) * lambda[k]) / (lambda[k] * v * (1 - s));
    mean += mu[k];
    ++free;
  }
  r.bound_multiplier.assign(n, 0.0);
  if (free == 0) {
    r.message = "every stage is at lambda = 1: no stage is left to give delta-v";
    return r;
  }
  mean /= free;
  r.multiplier_s_per_m = mean;
  for (std::size_t k = 0; k < n; ++k) {
    if (lambda[k] < 1 - tol.bound) {
      r.stationarity_residual = std::max(r.stationarity_residual, std::fabs(mu[k] / mean - 1));
    }
  }
  for (int k : r.active_bounds) {
    r.bound_multiplier[k] =
        1 - mean * problem.exhaust_velocity_mps[k] * (1 - problem.structural_ratio[k]);
  }
  if (std::fabs(r.delta_v_residual_mps) > tol.delta_v_relative * problem.delta_v_mps) {
    r.message = "delta-v equation not met: residual " + detail::num(r.delta_v_residual_mps) + " m/s";
    return r;
  }
  if (r.stationarity_residual > tol.stationarity) {
    r.message = "not stationary: the free stages' multipliers differ by " +
                detail::num(r.stationarity_residual) + " (relative)";
    return r;
  }
  for (int k : r.active_bounds) {
    if (r.bound_multiplier[k] < -tol.bound_multiplier) {
      r.message = "stage " + std::to_string(k) + " is held at lambda = 1 but its bound multiplier " +
                  detail::num(r.bound_multiplier[k]) + " is negative: the stage should exist";
      return r;
    }
  }
  r.satisfied = true;
  return r;
}

void conclude_with_optimality_check(const StagingProblem& problem, StagingSolution* solution,
                                    const OptimalityTolerances& tolerances) {
  const OptimalityReport kkt = check_optimality(problem, solution->lambda, tolerances);
  if (kkt.satisfied) {
    solution->status = Status::kConverged;
  } else {
    solution->status = Status::kUnverified;
    solution->message = "optimality check failed: " + kkt.message;
  }
}

}  // namespace stage_mass
}  // namespace libopt
