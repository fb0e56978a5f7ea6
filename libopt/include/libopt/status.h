#pragma once
// Termination statuses shared by every solver and problem of the toolkit.
// Drivers print them with to_string(), which gives the snake_case names
// used as the `status` key of every summary.json.

#include <string>

namespace libopt {

enum class Status {
  kConverged,           // solved to the requested tolerances
  kMaxIterations,       // iteration limit reached before convergence
  kSingularJacobian,    // Newton matrix could not be factorised
  kMeshLimit,           // mesh refinement needed more points than allowed
  kPrecisionLimit,      // the tolerance is below what rounding allows (every
                        // part still over it sits at its rounding floor)
  kNanDetected,         // a user function returned NaN or Inf
  kEvaluationFailure,   // a problem function could not be evaluated (e.g. the
                        // control solve found no minimum of the Hamiltonian)
  kIntegratorFailure,   // the ODE integrator stopped (step too small, ...)
  kSegmentBlowUp,       // a shooting segment diverged
  kStepUnderflow,       // continuation / line search step below its minimum
  kLineSearchFailure,   // no damped Newton step reduced the residual
  kUnreachable,         // the target cannot be reached: no solution exists
  kInfeasible,          // the constraints admit no point (direct methods)
  kInvalidInput,        // a problem statement or option was rejected
  kUnverified,          // converged, but a verification check failed
  kUserAbort,           // a callback asked to stop
  kSolverFailure,       // any other failure reported by a back-end
};

// snake_case name of the status ("converged", "max_iterations", ...).
std::string to_string(Status status);

// True only for kConverged.
inline bool succeeded(Status status) { return status == Status::kConverged; }

}  // namespace libopt
