#pragma once
// The staging NLP (staging_nlp.h) solved with any smooth NLP solver the
// caller passes in (this module calls none): the full problem with bounds
// 0 < λ ≤ 1 first; stages that end on λ = 1 are reported as active bounds
// and the reduced problem (those stages removed) is solved again from its
// own feasible start, because a solver stopped on a bound of a variable that
// should not exist leaves the other λ only as accurate as its bound
// handling. The result is checked by check_optimality (optimality.h).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/problems/stage_mass/staging_nlp.h"
#include "libopt/status.h"

namespace libopt {
namespace stage_mass {

// What one NLP solve returns to the strategy.
struct StagingNlpRun {
  Status status = Status::kSolverFailure;  // kConverged when usable
  std::string message;                     // the solver's one-line report
  Eigen::VectorXd x;                       // the solution (λ of nlp's free stages)
  int evaluations = 0;
};
// Solves `nlp` from `x0` (nlp.initial_guess()).
using StagingNlpSolver = std::function<StagingNlpRun(const StagingNlp& nlp, const Eigen::VectorXd& x0)>;

struct StagingNlpResult {
  StagingSolution solution;
  std::vector<double> full_lambda;  // λ of the full solve, before the reduced one
  bool reduced_solved = false;      // a bound was active and the reduced problem ran
};

// `bound_tolerance`: λ_k ≥ 1 − tol after the full solve counts as active.
// A stage that ends on the lower bound λ → 0 is a failure (an infinitely
// heavy vehicle). Status kConverged only when the KKT check passes.
StagingNlpResult solve_staging_nlp(const StagingProblem& problem, const StagingNlpSolver& solver,
                                   double bound_tolerance = 1e-7);

}  // namespace stage_mass
}  // namespace libopt
