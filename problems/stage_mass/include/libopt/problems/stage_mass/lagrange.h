#pragma once
// The classic Lagrange-multiplier solution of the staging problem. The
// stationarity of Σ ln λ_k − μ(Σ v_e,k ln(σ_k + (1−σ_k)λ_k) + Δv) gives each
// stage in closed form in terms of t = 1/μ (a velocity, 0 < t < min v_e,k):
//     λ_k(t) = σ_k t / ((1 − σ_k)(v_e,k − t)),
// and the Δv equation becomes one scalar equation, increasing in t,
//     Σ_k v_e,k ln(σ_k v_e,k / (v_e,k − t)) + Δv = 0,
// solved by Brent's method on the whole bracket (0, min v_e,k).
//
// That interior stationary point ignores the bounds; if it has a λ_k > 1 the
// stage should not exist. With the bounds, maximising the Lagrangian stage
// by stage clamps λ_k(t) to 1 for t ≥ (1 − σ_k) v_e,k — the active set follows
// from the same scalar equation — and the reduced problem (active stages
// removed) is solved again by the interior formula.

#include <vector>

#include "libopt/problems/stage_mass/staging_problem.h"

namespace libopt {
namespace stage_mass {

struct StationaryPoint {
  std::vector<double> lambda;   // may exceed 1 (then infeasible)
  double lambda_T = 0;
  double t_mps = 0;             // 1/μ
  bool feasible = false;        // every λ_k ≤ 1
};

struct LagrangeResult {
  StagingSolution solution;     // the bounded optimum
  StationaryPoint interior;     // stationary point of the full problem, bounds ignored
  StationaryPoint reduced;      // interior point of the reduced problem (= interior if no bound)
};

// Interior stationary point only (bounds ignored). Throws
// std::invalid_argument if check_staging_problem() does not pass.
StationaryPoint lagrange_stationary_point(const StagingProblem& problem);

// The bounded optimum; invalid or unreachable problems return the status of
// check_staging_problem() and its message.
LagrangeResult solve_lagrange(const StagingProblem& problem);

}  // namespace stage_mass
}  // namespace libopt
