// The closest reachable state (see libopt/reachability.h).
#include "libopt/reachability.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "libopt/relaxation.h"

namespace libopt {

Eigen::VectorXd event_constraints(const OcpProblem& problem, const OcpTrajectory& tr, int e) {
  if (e < 0 || e >= problem.num_events())
    throw std::invalid_argument("event_constraints: event " + std::to_string(e) + " is out of range (the problem has " +
                                std::to_string(problem.num_events()) + " events)");
  const int N = problem.num_phases();
  if (static_cast<int>(tr.phases.size()) != N || tr.event_times.size() != N + 1)
    throw std::invalid_argument("event_constraints: the trajectory does not fit the problem's phases and events");
  const Eigen::VectorXd xm = e > 0 ? Eigen::VectorXd(tr.phases[e - 1].x.rightCols(1)) : Eigen::VectorXd();
  const Eigen::VectorXd xp = e < N ? Eigen::VectorXd(tr.phases[e].x.leftCols(1)) : Eigen::VectorXd();
  const Eigen::VectorXd p = tr.parameters.size() == problem.num_parameters() ? tr.parameters : problem.parameters();
  EventEvaluation out;
  problem.event(e).evaluate(tr.event_times(e), xm, xp, p, DerivativeOrder::kValue, 1.0, nullptr, &out);
  return out.psi;
}

Reachability closest_reachable(const OcpProblem& problem, int event, const SolveOptions& options, const Guess* guess,
                               const ReachabilityOptions& reach) {
  if (!(reach.miss_tolerance > 0) || !std::isfinite(reach.miss_tolerance))
    throw std::invalid_argument("closest_reachable: miss_tolerance must be positive and finite");
  const OcpProblem relaxed = relax_event_constraints(problem, event, {}, reach.objective_weight);
  SolveOptions s = options;
  s.method = SolveMethod::kDirect;
  s.verify.check_resimulation = false;
  // The miss is the evidence, not the control: no control-rate re-solve of
  // a ringing relaxed optimum (path constraints of the statement stay).
  s.control_rate_weights.clear();
  Reachability out;
  // The relaxed statement has other multipliers and another NLP: only the
  // guess's states, controls, times and parameters carry over.
  Guess start;
  if (guess) {
    start = *guess;
    start.nu.clear();
    start.nlp = NlpWarmStart{};
  }
  out.closest = solve(relaxed, s, guess ? &start : nullptr);
  const SolveResult& r = out.closest;
  // Verification judges the relaxed statement's own accuracy; the evidence
  // is the direct solve's converged closest point.
  const SolveStep* direct = nullptr;
  for (const SolveStep& step : r.steps)
    if (step.method == "direct") direct = &step;
  out.status = r.trajectory.phases.empty() || !direct ? r.status : direct->status;
  out.message = r.trajectory.phases.empty() || !direct ? r.message : direct->message;
  // A mesh whose error estimate would not settle still locates the closest
  // state far more precisely than any sensible miss tolerance.
  if (out.status == Status::kMeshLimit && direct) out.status = Status::kConverged;
  if (out.status != Status::kConverged) return out;
  out.miss = event_constraints(problem, r.trajectory, event);
  out.scaled_miss = out.miss.cwiseQuotient(problem.constraint_scale(event));
  for (Eigen::Index i = 0; i < out.scaled_miss.size(); ++i) {
    const double a = std::isfinite(out.scaled_miss(i)) ? std::abs(out.scaled_miss(i)) : INFINITY;
    if (out.worst < 0 || a > out.max_scaled_miss) {
      out.max_scaled_miss = a;
      out.worst = static_cast<int>(i);
    }
  }
  out.reachable = out.max_scaled_miss <= reach.miss_tolerance;
  char miss[48];
  std::snprintf(miss, sizeof miss, "%.3g", out.max_scaled_miss);
  out.message = std::string("the closest reachable state misses ") + problem.event_name(event) + " by " + miss +
                " (scaled, largest at psi[" + std::to_string(out.worst) + "]): " +
                (out.reachable ? "reachable" : "unreachable");
  return out;
}

}  // namespace libopt
