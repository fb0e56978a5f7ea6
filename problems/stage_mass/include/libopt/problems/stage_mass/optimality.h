#pragma once
// First-order optimality (KKT) check of a staging solution, independent of
// the method that produced it. With the Lagrangian
//     L = Σ ln λ_k − μ (Σ v_e,k ln(σ_k + (1 − σ_k) λ_k) + Δv)
// every free stage gives the same multiplier
//     μ_k = (σ_k + (1 − σ_k) λ_k) / (λ_k v_e,k (1 − σ_k)),
// and a stage held at its upper bound λ_k = 1 needs a non-negative bound
// multiplier η_k = ∂L/∂λ_k at λ_k = 1 = 1 − μ v_e,k (1 − σ_k): removing it
// would not pay. The problem is convex in ln λ, so passing means optimal.

#include <string>
#include <vector>

#include "libopt/problems/stage_mass/staging_problem.h"

namespace libopt {
namespace stage_mass {

struct OptimalityTolerances {
  double bound = 1e-9;              // λ_k ≥ 1 − bound counts as on the bound
  double delta_v_relative = 1e-9;   // |Δv(λ) − Δv| ≤ tol · Δv
  double stationarity = 1e-7;       // max |μ_k / μ − 1| over free stages
  double bound_multiplier = 1e-9;   // η_k ≥ −tol
};

struct OptimalityReport {
  bool satisfied = false;
  std::string message;                  // what failed, empty when satisfied
  double delta_v_residual_mps = 0;      // Δv(λ) − Δv
  double multiplier_s_per_m = 0;        // μ (mean over free stages)
  double stationarity_residual = 0;     // max |μ_k / μ − 1|
  std::vector<int> active_bounds;       // stages with λ_k ≥ 1 − tol
  std::vector<double> bound_multiplier; // η_k at active stages, 0 elsewhere
};

OptimalityReport check_optimality(const StagingProblem& problem,
                                  const std::vector<double>& lambda,
                                  const OptimalityTolerances& tolerances = {});

// Ends a method's solution: kConverged when check_optimality passes on its
// λ, else kUnverified with the check's failure as the message.
void conclude_with_optimality_check(const StagingProblem& problem, StagingSolution* solution,
                                    const OptimalityTolerances& tolerances = {});

}  // namespace stage_mass
}  // namespace libopt
