#include "libopt/problems/stage_mass/staging_nlp_solve.h"

#include "libopt/problems/stage_mass/optimality.h"

namespace libopt {
namespace stage_mass {

StagingNlpResult solve_staging_nlp(const StagingProblem& problem, const StagingNlpSolver& solver,
                                   double bound_tolerance) {
  StagingNlpResult r;
  StagingSolution& s = r.solution;
  const ProblemCheck check = check_staging_problem(problem);
  s.max_delta_v_mps = check.max_delta_v_mps;
  if (!check.ok()) {
    s.status = check.status;
    s.message = check.message;
    return r;
  }
  const StagingNlp full(problem);
  const StagingNlpRun a = solver(full, full.initial_guess());
  s.evaluations = a.evaluations;
  if (a.status != Status::kConverged) {
    s.status = a.status;
    s.message = "full problem: " + a.message;
    return r;
  }
  r.full_lambda = full.full_lambda(a.x);
  std::vector<int> active;
  for (std::size_t k = 0; k < r.full_lambda.size(); ++k) {
    if (r.full_lambda[k] >= 1 - bound_tolerance) active.push_back(static_cast<int>(k));
    if (r.full_lambda[k] <= 10 * StagingNlp::kLowerBound) {
      s.status = Status::kSolverFailure;
      s.message = "stage " + std::to_string(k) + " ended on the lower bound lambda -> 0";
      return r;
    }
  }
  Eigen::VectorXd x = a.x;
  if (!active.empty()) {
    const StagingNlp reduced(problem, active);
    const StagingNlpRun b = solver(reduced, reduced.initial_guess());
    r.reduced_solved = true;
    s.evaluations += b.evaluations;
    if (b.status != Status::kConverged) {
      s.status = b.status;
      s.message = "reduced problem: " + b.message;
      return r;
    }
    x = b.x;
    s.lambda = reduced.full_lambda(x);
  } else {
    s.lambda = r.full_lambda;
  }
  s.active_bounds = active;
  s.reduced_lambda.assign(x.data(), x.data() + x.size());
  s.lambda_T = 1;
  for (double l : s.lambda) s.lambda_T *= l;
  OptimalityTolerances tol;
  tol.delta_v_relative = 1e-10;
  tol.stationarity = 1e-6;
  conclude_with_optimality_check(problem, &s, tol);
  return r;
}

}  // namespace stage_mass
}  // namespace libopt
