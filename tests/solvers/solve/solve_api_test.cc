// libopt::solve's contract: bad input answered with a status and a message,
// deterministic results, cancellation, guesses and results through JSON.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "double_integrator.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solve.h"
#include "libopt/solve_json.h"
#include "textbook_problems.h"

using namespace libopt;
using namespace libopt::testing;

TEST_CASE("solve: invalid input gives kInvalidInput with a message", "[solve]") {
  const OcpProblem p = make_double_integrator(Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1));
  SECTION("options") {
    SolveOptions o;
    o.guess_points = 1;
    const SolveResult r = solve(p, o);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.message == "invalid options: guess_points must be at least 2");
  }
  SECTION("a guess of the wrong shape") {
    Guess g = default_guess(p);
    g.phases[0].x.conservativeResize(3, Eigen::NoChange);
    const SolveResult r = solve(p, {}, &g);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.message == "invalid guess: guess phase 0: x has 3 rows, the phase 2 states");
  }
  SECTION("NaN in a guess") {
    Guess g = default_guess(p);
    g.phases[0].u(0, 1) = std::numeric_limits<double>::quiet_NaN();
    const SolveResult r = solve(p, {}, &g);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.message == "invalid guess: guess phase 0: u contains NaN or Inf");
  }
  SECTION("a guess with the wrong number of free-parameter values") {
    // (Free parameters are solved: tests/solvers/solve/free_parameter_solve_test.cc.)
    OcpProblem q = p;
    q.add_parameter(ParameterSpec::free("p", 0.0, -1.0, 1.0));
    Guess g = default_guess(p);
    g.free_parameters = Eigen::Vector2d(0.1, 0.2);
    const SolveResult r = solve(q, {}, &g);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.message.find("invalid guess: free_parameters must have one entry per free parameter") == 0);
  }
  SECTION("an invalid statement") {
    OcpProblem q;
    q.add_phase(make_phase(DoubleIntegrator{}));
    const SolveResult r = solve(q);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.message == "invalid problem: event 0 (start): not set (call set_event)");
  }
}

TEST_CASE("solve: deterministic, bit for bit", "[solve]") {
  const OcpProblem p = make_zermelo();
  const SolveResult a = solve(p), b = solve(p);
  REQUIRE(a.verified);
  CHECK(a.objective == b.objective);
  CHECK(a.trajectory.phases[0].x == b.trajectory.phases[0].x);
  CHECK(a.trajectory.phases[0].u == b.trajectory.phases[0].u);
}

TEST_CASE("solve: the progress callback can cancel", "[solve]") {
  SolveOptions o;
  int calls = 0;
  o.progress = [&](const SolveProgress& p) {
    ++calls;
    return p.step != "direct";  // stop once the direct step reports
  };
  const SolveResult r = solve(make_zermelo(), o);
  CHECK(r.status == Status::kUserAbort);
  CHECK(r.message == "cancelled by the progress callback");
  CHECK(calls == 2);  // the guess, then the direct step
}

TEST_CASE("solve: a result warm-starts the next solve through JSON", "[solve]") {
  const OcpProblem p = orbit_raising::make_problem();
  const SolveResult first = solve(p);
  REQUIRE(first.verified);
  const SolveResult back = result_from_json(to_json(first));
  CHECK(back.objective == first.objective);
  CHECK(back.status == first.status);
  CHECK(back.steps.size() == first.steps.size());
  CHECK(back.trajectory.phases[0].x == first.trajectory.phases[0].x);
  CHECK(back.verification.checks.size() == first.verification.checks.size());

  const Guess g = guess_from_json(to_json(to_guess(p, back)));
  REQUIRE(g.has_costates());
  const SolveResult warm = solve(p, {}, &g);
  INFO(warm.full_report());
  REQUIRE(warm.verified);
  // kAuto with costates goes straight to collocation.
  CHECK(warm.steps.front().method == "collocation");
  CHECK(std::abs(warm.objective - first.objective) < 1e-9);
  CHECK_THROWS_WITH(guess_from_json("{\"phases\": 3}"), Catch::Contains("guess_from_json: not a valid JSON"));
}

TEST_CASE("solve: an explicitly requested method that fails reports why", "[solve]") {
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  o.direct.max_iterations = 1;
  o.direct.mesh_refinement = false;
  const SolveResult r = solve(make_zermelo(), o);
  CHECK(r.status == Status::kMaxIterations);
  CHECK(r.message.find("direct:") == 0);
  CHECK_FALSE(r.verified);
}
