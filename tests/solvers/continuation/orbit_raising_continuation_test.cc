#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/continuation.h"

using namespace libopt;

namespace {

// A short, weak transfer deformed into a long one (t_f = 8, the thrust of
// the Bryson & Ho problem): final time and thrust move together along s.
orbit_raising::Parameters at(double s) {
  orbit_raising::Parameters p;
  p.final_time = 0.5 + s * (8.0 - 0.5);
  p.thrust = 0.02 + s * (0.1405 - 0.02);
  return p;
}

// Crude guess: stay on the initial circular orbit; constant costates.
MpbvpSolution circular_guess(const IndirectMpbvp& bvp, double final_time) {
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  g.x.resize(4, 11);
  for (int j = 0; j < 11; ++j) g.x.col(j) << 1.0, final_time * g.tau(j), 0.0, 1.0;
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -0.1, -0.1);
  return bvp.make_guess({g});
}

CorrectorResult collocate(const Mpbvp& problem, const MpbvpSolution& guess) {
  CollocationOptions options;
  options.residual_tolerance = 1e-7;
  options.newton.max_iterations = 25;
  const CollocationResult r = solve_collocation(problem, guess, options);
  return {r.summary.status, r.summary.message, r.solution, r.summary.newton_iterations};
}

}  // namespace

TEST_CASE("continuation reaches the orbit transfer that Newton from the crude guess cannot") {
  IndirectMpbvp target(orbit_raising::make_problem(at(1.0)));
  const CorrectorResult direct = collocate(target, circular_guess(target, 8.0));
  INFO("direct attempt: " << direct.message);
  CHECK(direct.status != Status::kConverged);

  const MpbvpFamily family = [](double s) {
    return std::make_shared<IndirectMpbvp>(orbit_raising::make_problem(at(s)));
  };
  std::vector<ContinuationProgress> log;
  ContinuationOptions options;
  options.progress = [&](const ContinuationProgress& p) {
    log.push_back(p);
    return true;
  };
  IndirectMpbvp easy(orbit_raising::make_problem(at(0.0)));
  const ContinuationResult r =
      continue_solution(family, collocate, circular_guess(easy, 0.5), 0.0, 1.0, options);
  INFO(r.summary.brief_report() << ": " << r.summary.message);
  REQUIRE(r.summary.status == Status::kConverged);
  // The target's final conditions hold and a tighter re-solve from the
  // continuation result agrees with it.
  const auto& y = r.solution.phases[0].y;
  const double r_final = y(0, y.cols() - 1);
  CHECK(r_final > 1.5252777);  // more time, same thrust: a larger orbit
  CHECK(std::abs(y(2, y.cols() - 1)) < 1e-10);
  CHECK(y(3, y.cols() - 1) == Approx(1.0 / std::sqrt(r_final)).epsilon(1e-10));
  CollocationOptions tight;
  tight.residual_tolerance = 1e-9;
  const CollocationResult refined = solve_collocation(target, r.solution, tight);
  REQUIRE(refined.summary.status == Status::kConverged);
  const auto& y2 = refined.solution.phases[0].y;
  CHECK(y2(0, y2.cols() - 1) == Approx(r_final).epsilon(1e-6));
  CHECK(r.summary.accepted_steps >= 2);
  REQUIRE(!log.empty());
  CHECK(log.back().s == Approx(1.0));
  CHECK(log.back().accepted);
}

TEST_CASE("continuation stops with step_underflow and the parameter reached") {
  // A corrector that cannot converge beyond s = 0.3 (as at a feasibility
  // boundary): the continuation must close in on it and report it.
  auto family = [](double s) {
    return std::make_shared<IndirectMpbvp>(orbit_raising::make_problem(at(std::min(s, 0.3))));
  };
  double current = 0.0;
  const MpbvpFamily tracking_family = [&](double s) {
    current = s;
    return family(s);
  };
  const Corrector fails_beyond = [&](const Mpbvp& problem, const MpbvpSolution& guess) {
    if (current > 0.3) return CorrectorResult{Status::kLineSearchFailure, "no solution here", guess, 3};
    return collocate(problem, guess);
  };
  ContinuationOptions options;
  options.min_step = 1e-3;
  IndirectMpbvp easy(orbit_raising::make_problem(at(0.0)));
  const ContinuationResult r =
      continue_solution(tracking_family, fails_beyond, circular_guess(easy, 0.5), 0.0, 1.0, options);
  INFO(r.summary.message);
  CHECK(r.summary.status == Status::kStepUnderflow);
  CHECK(r.summary.s_reached <= 0.3);
  CHECK(r.summary.s_reached > 0.3 - 2e-3);
  CHECK_THAT(r.summary.message, Catch::Contains("no solution here"));
}

TEST_CASE("continuation rejects invalid options") {
  ContinuationOptions options;
  options.cut = 1.5;
  const ContinuationResult r = continue_solution(nullptr, nullptr, MpbvpSolution(), 0.0, 1.0, options);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK_THAT(r.summary.message, Catch::Contains("cut must lie in (0, 1)"));
}
