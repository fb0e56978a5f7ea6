#include "libopt/status.h"

namespace libopt {

std::string to_string(Status status) {
  switch (status) {
    case Status::kConverged: return "converged";
    case Status::kMaxIterations: return "max_iterations";
    case Status::kSingularJacobian: return "singular_jacobian";
    case Status::kMeshLimit: return "mesh_limit";
    case Status::kPrecisionLimit: return "precision_limit";
    case Status::kNanDetected: return "nan_detected";
    case Status::kEvaluationFailure: return "evaluation_failure";
    case Status::kIntegratorFailure: return "integrator_failure";
    case Status::kSegmentBlowUp: return "segment_blow_up";
    case Status::kStepUnderflow: return "step_underflow";
    case Status::kLineSearchFailure: return "line_search_failure";
    case Status::kUnreachable: return "unreachable";
    case Status::kInfeasible: return "infeasible";
    case Status::kInvalidInput: return "invalid_input";
    case Status::kUnverified: return "unverified";
    case Status::kUserAbort: return "user_abort";
    case Status::kSolverFailure: return "solver_failure";
  }
  return "unknown";
}

}  // namespace libopt
