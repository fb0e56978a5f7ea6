// The 3-D VLS ascent (problems/vls ascent3d.h: 7 states, pitch and heading
// controls), through the one-call libopt::solve from the cold-start guess
// initial_guess_3d, as `vls_ascent --model 3d` solves it by default: due
// east (inclination = |pad latitude|, northward branch), the configuration's
// target radius, the pad moving with the Earth. Two configurations: `thesis`
// (3 burns, minimum time) and `vls-4stage` (4 burns and a coast, maximum
// final mass: the sweep's problem). Direct → collocation handoff (the
// reference: the driver's default path, the indirect optimum) and direct
// alone, its evaluations on each thread count. Each row's time includes libopt::verify.
#include <cmath>
#include <string>
#include <utility>

#include "cases.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"
#include "libopt/solve.h"
#include "solver_outcomes.h"

namespace bench {

namespace {

using namespace libopt;

// The vls_ascent driver's guess nodes per phase and collocation defect.
constexpr int kGuessNodes = 11;

Outcome ascent3d(const std::string& configuration, SolveMethod method, int threads = 1) {
  const vls::Configuration c = vls::named_configuration(configuration);
  const double inclination = std::abs(vls::pad_latitude_rad(c));
  const double radius = c.mission.target_radius_m;
  const vls::Ascent3dOptions options;
  const OcpProblem problem = vls::make_problem_3d(c, options, inclination, radius);
  const Guess guess =
      vls::initial_guess_3d(c, problem, inclination, radius, options, vls::AzimuthBranch::kNorthward, kGuessNodes);
  SolveOptions o;
  o.method = method;
  o.guess_points = kGuessNodes;
  o.collocation.residual_tolerance = 1e-6;
  o.collocation.newton.max_iterations = 40;
  o.direct = direct_options(threads);  // 21 nodes, as the driver's
  const SolveResult r = solve(problem, o, &guess);
  Outcome out = outcome_of(r);
  if (!r.trajectory.phases.empty()) {
    const auto& p = r.trajectory.phases.back();
    out.objective = p.x(6, p.x.cols() - 1);  // final mass, kg
  }
  return out;
}

}  // namespace

std::vector<Case> vls3d_cases(const std::vector<int>& threads) {
  std::vector<Case> cases;
  for (const auto& [problem, configuration] :
       {std::pair<std::string, std::string>{"vls3d", "thesis"}, {"vls3d_4stage", "vls-4stage"}}) {
    const std::string reference = problem + "/direct+indirect";
    const std::string c = configuration;
    cases.push_back({problem, "direct+indirect", 1, reference,
                     [c]() { return ascent3d(c, SolveMethod::kDirectThenCollocation); }});
    for (int t : threads)
      cases.push_back({problem, "direct", t, reference, [c, t]() { return ascent3d(c, SolveMethod::kDirect, t); }});
  }
  return cases;
}

}  // namespace bench
