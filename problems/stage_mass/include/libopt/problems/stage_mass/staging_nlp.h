#pragma once
// The optimal-distribution problem stated for a generic smooth NLP solver
// (lecture §4.4): decision variables λ_k of the free stages, objective to
// minimise, one equality constraint (the Δv equation), bounds 0 < λ_k ≤ 1.
// Values and exact gradients come from forward-mode AD of the rocket
// equation (rocket_equation.h). This class knows no solver.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "libopt/problems/stage_mass/staging_problem.h"
#include "libopt/smooth_nlp.h"

namespace libopt {
namespace stage_mass {

enum class StagingObjective {
  // −ln λ_T = −Σ ln λ_k: the same maximiser as −λ_T, but O(1) in value and
  // gradient whatever the number of stages, so solver tolerances mean the same.
  kNegativeLogPayloadRatio,
  // −λ_T, the lecture's form (§4.4).
  kNegativePayloadRatio,
};

class StagingNlp {
 public:
  // `fixed_at_one`: stages held at λ = 1 (the reduced problem). Throws
  // std::invalid_argument if the problem is invalid or an index is bad.
  explicit StagingNlp(StagingProblem problem, std::vector<int> fixed_at_one = {},
                      StagingObjective objective = StagingObjective::kNegativeLogPayloadRatio);

  // Number of decision variables (free stages).
  int dimension() const { return static_cast<int>(free_.size()); }

  // Objective value; fills `gradient` (size dimension()) when not null.
  double objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const;
  // (Δv(λ) − Δv_required) / Δv_required: zero on the constraint.
  double delta_v_constraint(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const;

  // The NLP in the solver-neutral form (libopt/smooth_nlp.h); its functions
  // refer to this object, which must outlive it.
  SmoothNlp statement() const;

  Eigen::VectorXd lower_bounds() const;  // small positive: λ = 0 is a vehicle of infinite mass
  Eigen::VectorXd upper_bounds() const;  // 1: the stage vanishes
  // Equal payload ratios that meet the Δv equation: a feasible start that
  // favours no stage.
  Eigen::VectorXd initial_guess() const;

  // λ of every stage of the full problem (1 at the fixed stages).
  std::vector<double> full_lambda(const Eigen::VectorXd& x) const;
  const std::vector<int>& free_stages() const { return free_; }
  const StagingProblem& problem() const { return problem_; }

  static constexpr double kLowerBound = 1e-8;

 private:
  StagingProblem problem_;
  std::vector<int> fixed_;
  std::vector<int> free_;
  StagingObjective objective_;
};

}  // namespace stage_mass
}  // namespace libopt
