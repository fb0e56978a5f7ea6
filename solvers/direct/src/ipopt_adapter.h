#pragma once
// One Ipopt solve of a Transcription. The only file that sees Ipopt headers
// is ipopt_adapter.cc; this interface is Ipopt-free.

#include <string>

#include <Eigen/Core>

#include "libopt/solvers/direct.h"
#include "libopt/status.h"
#include "transcription.h"

namespace libopt::direct_internal {

struct IpoptRun {
  Status status = Status::kSolverFailure;
  std::string ipopt_status;  // return code name
  std::string message;
  int iterations = 0;
  int constraint_evaluations = 0, jacobian_evaluations = 0, hessian_evaluations = 0;
  // Wall time of this solve (see DirectSummary): in the evaluation
  // callbacks, and in Ipopt itself (the rest of run_ipopt).
  double evaluation_time_s = 0.0, ipopt_time_s = 0.0;
  bool has_solution = false;  // finalize_solution was called
  double objective = 0.0;     // scaled J̃
  Eigen::VectorXd x, lambda;  // primal point and constraint multipliers
  Eigen::VectorXd z_lower, z_upper;  // bound multipliers
  bool hessian_failed = false;  // the Lagrangian Hessian was not finite where f, g were
  std::string non_finite;       // where a function first returned NaN/Inf (see Workspace)
};

// `pools` null: the evaluations on the calling thread. `warm` null:
// Ipopt's own initialisation (least-squares constraint multipliers, bound
// multipliers 1).
IpoptRun run_ipopt(const Transcription& nlp, const Eigen::VectorXd& start, const DirectOptions& options,
                   EvaluationPools* pools, const WarmStart* warm = nullptr);

}  // namespace libopt::direct_internal
