#pragma once
// Smooth constrained parameter optimisation through NLopt:
//     minimise f(x)  subject to  c_i(x) = 0,  d_j(x) ≤ 0,  lower ≤ x ≤ upper,
// with exact gradients supplied by the caller. Generic: it knows nothing of
// the problem behind the functions. NLopt's headers stay out of this API.
//
// Every call builds its own NLopt object, so concurrent calls are safe as
// long as the user's functions are. Nothing is printed; pass a LogCallback.
// An exception thrown by a user function stops the run and is rethrown.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/logging.h"
#include "libopt/smooth_nlp.h"
#include "libopt/status.h"

namespace libopt {

// The problem statement is the solver-neutral libopt::SmoothNlp.
using NloptConstraint = SmoothConstraint;
using NloptProblem = SmoothNlp;

enum class NloptAlgorithm {
  kSlsqp,                // NLOPT_LD_SLSQP: sequential quadratic programming (Kraft)
  kAugLagLbfgs,          // NLOPT_AUGLAG around NLOPT_LD_LBFGS: fast, but its line
                         // search can fail (FAILURE) at tight tolerances
  kAugLagMma,            // NLOPT_AUGLAG around NLOPT_LD_MMA: robust, slow to high accuracy
  kMma,                  // NLOPT_LD_MMA: inequality constraints only
};
std::string to_string(NloptAlgorithm algorithm);  // "slsqp", "auglag_lbfgs", "auglag_mma", "mma"
// Parses a name of to_string(); false if unknown.
bool parse_nlopt_algorithm(const std::string& name, NloptAlgorithm* algorithm);

struct NloptOptions {
  NloptAlgorithm algorithm = NloptAlgorithm::kSlsqp;
  double ftol_rel = 1e-15;       // stop when |Δf| ≤ ftol_rel·|f|
  double ftol_abs = 0;           // 0: not used
  double xtol_rel = 1e-13;       // stop when |Δx_i| ≤ xtol_rel·|x_i|
  double xtol_abs = 0;           // 0: not used
  int max_evaluations = 2000;    // objective evaluations
  double max_time_s = 0;         // 0: no limit
  // Largest constraint violation (bounds included) accepted as converged.
  double feasibility_tolerance = 1e-10;
  LogCallback log;               // one kDebug line per objective evaluation

  // True if every option is in range; otherwise fills `why` (if given).
  bool validate(std::string* why = nullptr) const;
};

struct NloptSummary {
  // kConverged: NLopt met a tolerance at a feasible point. kInfeasible: it
  // stopped at a point violating a constraint. kMaxIterations: evaluation or
  // time limit. kNanDetected: a function returned NaN/Inf. kInvalidInput:
  // bad options or problem. kSolverFailure: NLopt failed or was
  // roundoff-limited.
  Status status = Status::kSolverFailure;
  std::string message;
  std::string algorithm;          // to_string(NloptAlgorithm)
  std::string nlopt_result;       // NLopt's own result name ("FTOL_REACHED", ...)
  int evaluations = 0;            // objective evaluations
  double objective = 0;           // f at the returned x
  double max_constraint_violation = 0;
  std::string worst_constraint;   // name of the most violated constraint or bound
  double solve_time_s = 0;

  bool usable() const { return status == Status::kConverged; }
  std::string brief_report() const;
  std::string full_report() const;
};

struct NloptResult {
  Eigen::VectorXd x;   // best point found (x0 if the run could not start)
  NloptSummary summary;
};

NloptResult nlopt_minimize(const NloptProblem& problem, const Eigen::VectorXd& x0,
                           const NloptOptions& options = NloptOptions());

}  // namespace libopt
