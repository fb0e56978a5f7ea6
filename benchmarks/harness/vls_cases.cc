// VLS ascent, thesis configuration, through the one-call libopt::solve on
// the problem's statement and its cold-start guess: collocation (the
// reference; continuation along aero_scale if the cold start fails),
// direct → indirect handoff, direct Ipopt (its evaluations on each thread
// count) and multiple shooting per thread count (from the collocation solution: its time and counts include that
// serial solve), and kAuto with no guess at all. Each row's time includes
// libopt::verify (CVODES re-simulation).
#include "cases.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/solve.h"
#include "solver_outcomes.h"

namespace bench {

namespace {

using namespace libopt;

constexpr const char* kProblem = "vls_thesis";
const std::string kReference = std::string(kProblem) + "/collocation";

Outcome ascent(SolveMethod method, int threads, bool cold_guess) {
  const vls::Configuration c = vls::named_configuration("thesis");
  const OcpProblem problem = vls::make_problem(c);
  SolveOptions o;
  o.method = method;
  // The vls_ascent driver's settings: defect 1e-6 (every check met with a
  // 10-20x margin), 8 shooting segments per phase.
  o.collocation.residual_tolerance = 1e-6;
  o.collocation.newton.max_iterations = 40;
  o.shooting.threads = threads;
  o.collocation.threads = threads;
  o.direct = direct_options(method == SolveMethod::kDirect ? threads : 1);
  const Guess guess = vls::cold_start_guess(c, problem);
  const SolveResult r = solve(problem, o, cold_guess ? &guess : nullptr);
  Outcome out = outcome_of(r);
  if (!r.trajectory.phases.empty()) {
    const auto& p = r.trajectory.phases.back();
    out.objective = p.x(4, p.x.cols() - 1);  // final mass, kg
  }
  return out;
}

}  // namespace

std::vector<Case> vls_cases(const std::vector<int>& threads) {
  std::vector<Case> cases;
  for (int t : threads)
    cases.push_back({kProblem, "collocation", t, kReference,
                     [=]() { return ascent(SolveMethod::kCollocation, t, true); }});
  cases.push_back({kProblem, "direct+indirect", 1, kReference,
                   []() { return ascent(SolveMethod::kDirectThenCollocation, 1, true); }});
  cases.push_back({kProblem, "solve_auto_no_guess", 1, kReference,
                   []() { return ascent(SolveMethod::kAuto, 1, false); }});
  for (int t : threads)
    cases.push_back({kProblem, "direct", t, kReference, [=]() { return ascent(SolveMethod::kDirect, t, true); }});
  for (int t : threads)
    cases.push_back({kProblem, "shooting", t, kReference, [=]() { return ascent(SolveMethod::kShooting, t, true); }});
  return cases;
}

}  // namespace bench
