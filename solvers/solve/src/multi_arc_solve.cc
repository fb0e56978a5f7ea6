// Solves on a detected control structure (see libopt/multi_arc_solve.h).
#include "libopt/multi_arc_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "indirect_steps.h"
#include "libopt/solvers/direct.h"

namespace libopt {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void add_arc_checks(const ArcConditions& c, const MultiArcTolerances& tol, Verification* v) {
  if (!c.ok) {
    v->checks.push_back({"switching_sign", INFINITY, tol.switching_sign, false, c.error});
  } else {
    v->checks.push_back({"switching_sign", c.bang_sign, tol.switching_sign, c.bang_sign <= tol.switching_sign,
                         "largest wrong-signed scaled switching function on a bang arc" +
                             (c.bang_where.empty() ? std::string() : ", at " + c.bang_where)});
    if (c.has_singular) {
      v->checks.push_back({"singular_switching", c.singular_residual, tol.singular_switching,
                           c.singular_residual <= tol.singular_switching,
                           "largest |scaled switching function| on a singular arc, at " + c.singular_where});
      v->checks.push_back({"kelley", c.kelley, tol.kelley, c.kelley >= tol.kelley,
                           "smallest -d/du S'' (scaled) on a singular arc (must be at least the threshold), at " +
                               c.kelley_where});
    }
  }
  v->passed = std::all_of(v->checks.begin(), v->checks.end(), [](const VerificationCheck& k) { return k.passed; });
}

MultiArcResult solve_multi_arc(const OcpProblem& problem, const std::vector<ArcPlan>& plans, const Guess& guess,
                               const SolveOptions& options, const MultiArcTolerances& tolerances) {
  MultiArcResult r;
  std::shared_ptr<MultiArcProblem> ma;
  try {
    ma = std::make_shared<MultiArcProblem>(problem, plans);
  } catch (const std::invalid_argument& e) {
    r.message = e.what();
    return r;
  }
  r.formulation = ma;
  const OcpProblem& expanded = ma->expanded();
  // 1. Direct on the structure.
  auto t0 = std::chrono::steady_clock::now();
  const Guess split = ma->split(guess);
  const std::vector<StateGuess> states = split.state_guesses();
  DirectOptions dopt = options.direct;
  if (!dopt.log) dopt.log = options.log;
  const OcpProblem dp = ma->direct_problem();
  const DirectResult d = solve_direct(dp, &states, dopt);
  r.direct.step = {"direct (multi-arc)", d.summary.status, d.summary.message, d.summary.iterations,
                   d.summary.constraint_evaluations, d.summary.jacobian_evaluations, d.summary.hessian_evaluations,
                   seconds_since(t0)};
  r.direct.solved = d.status == Status::kConverged;
  Guess indirect_start = split;
  if (!d.phases.empty()) {
    r.direct.trajectory = to_trajectory(d);
    r.direct.trajectory.nu = d.nu_physical;
    r.direct.trajectory.parameters = dp.parameters();
    evaluate_along(dp, &r.direct.trajectory);
    r.direct.objective = d.summary.objective;
    r.direct.arcs = ma->arcs(r.direct.trajectory);
    r.direct.verification = verify(dp, r.direct.trajectory, options.verify);
    indirect_start = to_guess(expanded, r.direct.trajectory);
  }
  // 2. Collocation (then shooting) on the multi-arc MPBVP.
  t0 = std::chrono::steady_clock::now();
  std::unique_ptr<IndirectMpbvp> bvp;
  try {
    bvp = std::make_unique<IndirectMpbvp>(expanded, ma->indirect_options());
  } catch (const std::invalid_argument& e) {
    r.message = std::string("multi-arc indirect: ") + e.what();
    return r;
  }
  IndirectOutcome c = run_collocation(*bvp, indirect_guess(*bvp, indirect_start), options, "collocation (multi-arc)");
  if (c.converged && options.method == SolveMethod::kShooting) {
    const IndirectOutcome s = run_shooting(*bvp, c.solution, options, "shooting (multi-arc)");
    c.converged = s.converged;
    c.solution = s.solution;
    c.step.method = s.step.method;
    c.step.status = s.step.status;
    c.step.message = s.step.message;
    c.step.iterations += s.step.iterations;
  }
  c.step.wall_time_s = seconds_since(t0);
  r.indirect.step = c.step;
  r.indirect.solved = c.converged;
  if (!c.converged) {
    r.message = "multi-arc indirect: " + c.step.message;
    return r;
  }
  r.indirect.trajectory = indirect_trajectory(*bvp, c.solution);
  r.indirect.objective = indirect_objective(*bvp, c.solution);
  r.indirect.arcs = ma->arcs(r.indirect.trajectory);
  // 3. Verification on the expanded problem, with the arc checks.
  r.indirect.verification = verify(expanded, r.indirect.trajectory, options.verify);
  r.conditions = ma->check(r.indirect.trajectory);
  add_arc_checks(r.conditions, tolerances, &r.indirect.verification);
  if (!r.indirect.verification.passed) r.message = "multi-arc indirect not verified: " + r.indirect.verification.failures();
  return r;
}

}  // namespace libopt
