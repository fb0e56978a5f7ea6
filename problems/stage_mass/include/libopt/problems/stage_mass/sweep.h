#pragma once
// The semi-analytic method of Tewari (lecture §4.1): with β_k = v_e,k/v_e,1
// and α_k = λ_k/λ_1, every choice of α_2..α_N fixes λ_1 through the Δv
// equation (8) — a scalar root — and λ_T = λ_1^N Π α_k (9). The α_k are swept
// over a logarithmic grid, the best grid cell brackets the maximum, and the
// maximum is refined by scalar root finds on ∂ln λ_T/∂ln α_k = 0 (nested, one
// coordinate per level; ln λ_T is concave in ln α, so each is a monotone
// bracketed root). The derivative of λ_1(α) comes from AD of the rocket
// equation and the implicit-function theorem.
//
// Bounds (lecture step 8): if the refined stationary point has a λ_k > 1,
// those stages should not exist; they are held at λ = 1 and the reduced
// problem is swept again, until the stationary point is feasible. The
// result is then checked with check_optimality().

#include <string>
#include <vector>

#include "libopt/problems/stage_mass/staging_problem.h"

namespace libopt {
namespace stage_mass {

struct SweepOptions {
  int points_per_dimension = 201;  // grid points per α_k (reduced to fit max_grid_points)
  int max_grid_points = 40401;     // total grid budget per level
  double alpha_min = 1e-3;         // grid range of every α_k
  double alpha_max = 1e3;
  int max_stages = 5;              // refinement cost grows like 50^(N−1)

  bool validate(std::string* why = nullptr) const;
};

struct SweepSample {
  std::vector<double> alpha;  // α_2..α_N of the level's free stages
  double lambda_1 = 0;        // root of eq. (8), not capped at 1
  double lambda_T = 0;
  bool feasible = false;      // every λ_k = α_k λ_1 ≤ 1
};

// One sweep over the free stages of a (possibly reduced) problem.
struct SweepLevel {
  std::vector<int> stages;            // 0-based stages of the full problem swept here
  int points_per_dimension = 0;
  std::vector<SweepSample> samples;   // row-major over α_2, α_3, ...
  int best_sample = -1;               // max λ_T over the grid, bounds ignored
  int best_feasible_sample = -1;      // max λ_T over feasible grid points
  bool best_feasible_on_edge = false; // a grid neighbour of it is infeasible
  std::vector<double> stationary_lambda;  // refined stationary point (free stages)
  double stationary_lambda_T = 0;
  bool stationary_feasible = false;
};

struct SweepResult {
  StagingSolution solution;
  std::vector<SweepLevel> levels;   // levels[0] the full problem, then reduced ones
};

SweepResult solve_sweep(const StagingProblem& problem, const SweepOptions& options = {});

}  // namespace stage_mass
}  // namespace libopt
