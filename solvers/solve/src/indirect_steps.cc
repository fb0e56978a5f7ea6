#include "indirect_steps.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "libopt/scaling.h"
#include "libopt/solvers/continuation.h"
#include "libopt/verify.h"

namespace libopt {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

IndirectOutcome run_collocation(const IndirectMpbvp& bvp, const MpbvpSolution& start, const SolveOptions& options,
                                const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  CollocationOptions o = options.collocation;
  if (!o.newton.log) o.newton.log = options.log;
  const CollocationResult c = solve_collocation(bvp, start, o);
  IndirectOutcome out;
  out.converged = c.summary.status == Status::kConverged;
  out.solution = c.solution;
  out.step = {label,
              c.summary.status,
              c.summary.message,
              c.summary.newton_iterations,
              c.summary.rhs_evaluations,
              c.summary.jacobian_evaluations,
              0,
              seconds_since(t0)};
  return out;
}

IndirectOutcome run_shooting(const IndirectMpbvp& bvp, const MpbvpSolution& start, const SolveOptions& options,
                             const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  ShootingOptions o = options.shooting;
  if (!o.newton.log) o.newton.log = options.log;
  const ShootingResult r = solve_shooting(bvp, start, o);
  IndirectOutcome out;
  out.converged = r.summary.status == Status::kConverged;
  out.solution = r.solution;
  out.step = {label,
              r.summary.status,
              r.summary.message,
              r.summary.iterations,
              r.summary.rhs_evaluations,
              r.summary.jacobian_evaluations,
              0,
              seconds_since(t0)};
  return out;
}

IndirectOutcome run_indirect_homotopy(const OcpProblem& stated, const Guess& guess, const SolveOptions& options,
                                      const std::function<bool(const std::string&)>& say) {
  const auto t0 = std::chrono::steady_clock::now();
  const int h = stated.homotopy_parameter();
  const double target = stated.parameter(h).value, begin = stated.parameter(h).homotopy_start;
  auto at = [&](double s) {
    OcpProblem p = stated;
    p.set_parameter_value(h, begin + s * (target - begin));
    return p;
  };
  // Explore on coarse meshes; the end point is refined to the tolerance asked for.
  SolveOptions explore = options;
  explore.collocation.residual_tolerance = std::max(options.collocation.residual_tolerance, 1e-5);
  int iterations = 0;
  std::int64_t rhs = 0, jac = 0;
  const Corrector corrector = [&](const Mpbvp& p, const MpbvpSolution& g) {
    const IndirectOutcome c = run_collocation(static_cast<const IndirectMpbvp&>(p), g, explore, "collocation");
    iterations += c.step.iterations;
    rhs += c.step.function_evaluations;
    jac += c.step.jacobian_evaluations;
    return CorrectorResult{c.step.status, c.step.message, c.solution, c.step.iterations};
  };
  const MpbvpFamily family = [&](double s) { return std::make_shared<IndirectMpbvp>(at(s)); };
  ContinuationOptions co;
  co.initial_step = 0.25;
  co.max_steps = options.max_homotopy_steps;
  co.progress = [&](const ContinuationProgress& p) {
    return say(stated.parameter_name(h) + " = " + std::to_string(begin + p.s * (target - begin)) +
               (p.accepted ? " accepted" : " rejected") + " (" + std::to_string(p.iterations) + " Newton iterations)");
  };
  const IndirectMpbvp start_bvp(at(0.0));
  const ContinuationResult cr = continue_solution(family, corrector, indirect_guess(start_bvp, guess), 0.0, 1.0, co);
  IndirectOutcome out;
  out.step = {"collocation (homotopy in " + stated.parameter_name(h) + ")", cr.summary.status, cr.summary.message,
              iterations, rhs, jac, 0, 0.0};
  if (cr.summary.status == Status::kConverged) {
    const IndirectMpbvp bvp(stated);
    const IndirectOutcome fine = run_collocation(bvp, cr.solution, options, "collocation");
    out.converged = fine.converged;
    out.solution = fine.solution;
    out.step.status = fine.step.status;
    out.step.message = "continuation: " + cr.summary.brief_report() + "; then " + fine.step.message;
    out.step.iterations += fine.step.iterations;
    out.step.function_evaluations += fine.step.function_evaluations;
    out.step.jacobian_evaluations += fine.step.jacobian_evaluations;
  }
  out.step.wall_time_s = seconds_since(t0);
  return out;
}

OcpTrajectory indirect_trajectory(const IndirectMpbvp& bvp, const MpbvpSolution& solution) {
  OcpTrajectory tr = bvp.trajectory(solution);
  evaluate_along(bvp.problem(), &tr);
  return tr;
}

double indirect_objective(const IndirectMpbvp& bvp, const MpbvpSolution& solution) {
  const OcpProblem& problem = bvp.problem();
  const int N = problem.num_phases();
  const double T = problem.time_scale(), J = problem.cost_scale();
  // Every evaluation at the solution's free parameters.
  const Eigen::VectorXd parameters = bvp.parameters(solution.parameters);
  const ParameterOverride guard(&parameters);
  double total = 0.0;
  for (int e = 0; e <= N; ++e) {
    if (!problem.event(e).has_cost()) continue;
    const ScaledEvent ev(problem, e);
    const Eigen::VectorXd xm = e > 0 ? Eigen::VectorXd(solution.phases[e - 1].y.col(solution.phases[e - 1].y.cols() - 1).head(ev.num_minus())) : Eigen::VectorXd();
    const Eigen::VectorXd xp = e < N ? Eigen::VectorXd(solution.phases[e].y.col(0).head(ev.num_plus())) : Eigen::VectorXd();
    EventEvaluation out;
    ev.evaluate(bvp.scaled_event_time(e, solution.parameters), xm, xp, DerivativeOrder::kValue, 1.0, nullptr, &out);
    total += J * out.phi;
  }
  for (int k = 0; k < N; ++k) {
    if (!problem.phase(k).has_running_cost()) continue;
    const ScaledPhase& sp = bvp.scaled_phase(k);
    const int n = sp.num_states();
    const MpbvpPhaseMesh& mesh = solution.phases[k];
    const double ta = bvp.scaled_event_time(k, solution.parameters);
    const double tb = bvp.scaled_event_time(k + 1, solution.parameters);
    // L̃ = (T/J) L, so ∫ L dt = J ∫ L̃ dt̃ = J (t̃_b − t̃_a) ∫ L̃ dτ.
    auto running = [&](double tau, const Eigen::VectorXd& y, bool* ok) {
      const double t = ta + tau * (tb - ta);
      const ControlSolution c = bvp.solve_control(k, t, y.head(n), y.tail(n));
      if (!c.ok) *ok = false;
      PhaseEvaluation e;
      sp.evaluate(t, y.head(n), c.u, DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &e);
      return e.L;
    };
    bool ok = true;
    double integral = 0.0;
    Eigen::VectorXd Fa, Fb;
    std::string error;
    for (Eigen::Index j = 0; j + 1 < mesh.tau.size(); ++j) {
      const double a = mesh.tau(j), b = mesh.tau(j + 1), h = b - a;
      const Eigen::VectorXd ya = mesh.y.col(j), yb = mesh.y.col(j + 1);
      if (!bvp.rhs(k, a, ya, solution.parameters, Fa, nullptr, nullptr, &error) ||
          !bvp.rhs(k, b, yb, solution.parameters, Fb, nullptr, nullptr, &error))
        return NAN;
      const Eigen::VectorXd ym = 0.5 * (ya + yb) + h / 8.0 * (Fa - Fb);
      integral += h / 6.0 * (running(a, ya, &ok) + 4.0 * running(0.5 * (a + b), ym, &ok) + running(b, yb, &ok));
    }
    if (!ok) return NAN;
    total += J * (tb - ta) * integral;
    (void)T;
  }
  return total;
}

}  // namespace libopt
