#pragma once
// Is a target reachable at all? When no feasible optimum is found, the
// evidence is the closest state the dynamics, bounds and the other
// constraints allow: the minimum-violation form of the problem (the
// target event's constraints ψ_e = 0 move into the cost as a scaled
// least-squares penalty, libopt/relaxation.h), solved by direct
// transcription, which enforces every bound and path constraint. A miss
// above the tolerance is the evidence that the target cannot be reached;
// a miss within it means the target is reachable after all, and the
// closest trajectory is a feasible start for the original problem.
#include <string>

#include <Eigen/Core>

#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/solve.h"
#include "libopt/status.h"

namespace libopt {

struct ReachabilityOptions {
  // Weight of the original objective beside the penalty (keeps the closest
  // point's control unique; moves the closest point by O(weight)).
  double objective_weight = 1e-4;
  // Largest |ψ_i / constraint_scale_i| of a closest state that still
  // reaches the target.
  double miss_tolerance = 1e-3;
};

struct Reachability {
  // kConverged: the minimum-violation solve's direct step converged (or
  // ended at its mesh-refinement limit with a trajectory, which locates the
  // closest state far better than miss_tolerance) and the miss is
  // evidence; otherwise its status (and `message` says why).
  Status status = Status::kSolverFailure;
  std::string message;
  bool reachable = false;       // converged and max_scaled_miss ≤ miss_tolerance
  Eigen::VectorXd miss;         // ψ_e at the closest state, the problem's units
  Eigen::VectorXd scaled_miss;  // ψ_e,i / constraint_scale_i
  double max_scaled_miss = 0.0;
  int worst = -1;               // index of the largest scaled miss
  // The minimum-violation solve (its trajectory fits the original problem's
  // phases: a start for the original problem or for a neighbour's search).
  SolveResult closest;
};

// The closest reachable state to event `event`'s constraints of `problem`,
// from `guess` (null: the default guess). The solve uses `options` with the
// method set to kDirect and re-simulation off (the closest point, not its
// accuracy, is the evidence). Throws std::invalid_argument for an event out
// of range or a problem relax_event_constraints refuses.
Reachability closest_reachable(const OcpProblem& problem, int event, const SolveOptions& options,
                               const Guess* guess = nullptr, const ReachabilityOptions& reach = {});

// ψ of event `event` of `problem` at `trajectory` (its event time and
// states, the trajectory's parameters), in the problem's units.
Eigen::VectorXd event_constraints(const OcpProblem& problem, const OcpTrajectory& trajectory, int event);

}  // namespace libopt
