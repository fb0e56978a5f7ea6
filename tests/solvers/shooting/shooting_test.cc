// solve_shooting on small problems: a multi-phase solve with a parameter,
// the failure statuses (blow-up, NaN, refused rhs, CVODES giving up) naming
// the segment, and option validation.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/shooting.h"
#include "toy_problems.h"

using namespace libopt;
using shooting_test::ScalarProblem;
using shooting_test::TwoPhaseOscillator;

namespace {

MpbvpSolution linear_guess(double slope) {
  MpbvpSolution s;
  MpbvpPhaseMesh m;
  m.tau = Eigen::VectorXd::LinSpaced(2, 0.0, 1.0);
  m.y.resize(1, 2);
  m.y << 0.0, slope;
  s.phases.push_back(m);
  s.parameters.resize(0);
  return s;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("shooting solves a two-phase problem with an unknown parameter") {
  const TwoPhaseOscillator problem;
  MpbvpSolution guess;
  for (int k = 0; k < 2; ++k) {
    MpbvpPhaseMesh m;
    m.tau = Eigen::VectorXd::LinSpaced(2, 0.0, 1.0);
    m.y = Eigen::MatrixXd::Zero(2, 2);
    m.y.row(0) << 1.0 - k, -k;  // cos falls from 1 to −1 over both phases
    guess.phases.push_back(m);
  }
  guess.parameters = Eigen::VectorXd::Constant(1, 1.3);
  ShootingOptions options;
  options.segments_per_phase = 3;
  options.threads = 2;
  const ShootingResult r = solve_shooting(problem, guess, options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  CHECK(r.solution.parameters(0) == Approx(M_PI / 2).epsilon(1e-10));
  CHECK(r.summary.segments == 6);
  CHECK(r.summary.unknowns == 6 * 2 + 1);
  // Phase 1 ends at total angle 2p = π: y = (−1, 0).
  const auto& y1 = r.solution.phases[1].y;
  CHECK(y1(0, y1.cols() - 1) == Approx(-1.0).epsilon(1e-10));
  // Phase 0 ends at angle π/2 on the fine mesh, which passes through
  // τ = 0.5 (a node: 3 segments × 10 intervals).
  CHECK(r.solution.interpolate(0, 0.5)(0) == Approx(std::cos(M_PI / 4)).margin(1e-10));
}

TEST_CASE("a segment that blows up gives kSegmentBlowUp and names the segment") {
  // y' = y² from the guess y = 12τ: segment 2 starts at y(0.5) = 6 and
  // blows up at τ = 0.5 + 1/6; segments 0 and 1 survive, segment 3 (from
  // y = 9) blows up too, but the first failing segment is reported.
  const ScalarProblem problem(ScalarProblem::Mode::kRiccati);
  ShootingOptions options;
  options.segments_per_phase = 4;
  options.threads = 3;
  const ShootingResult r = solve_shooting(problem, linear_guess(12.0), options);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kSegmentBlowUp);
  CHECK(r.summary.failed_phase == 0);
  CHECK(r.summary.failed_segment == 2);
  CHECK(r.summary.failed_tau_begin == 0.5);
  CHECK(r.summary.failed_tau_end == 0.75);
  CHECK(r.summary.failed_tau == Approx(0.5 + 1.0 / 6.0).margin(1e-6));
  CHECK(contains(r.summary.message, "segment 2 of phase 0"));
  CHECK(contains(r.summary.failure_reason, "exceeds blow_up_bound"));
  CHECK(r.solution.check_shape(problem).empty());  // the iterate is returned
}

TEST_CASE("NaN in the right-hand side gives kNanDetected and names the segment") {
  // y' = −1 + 0·log y from y = 0.1 at every segment start: y < 0 after 0.1.
  const ScalarProblem problem(ScalarProblem::Mode::kNanLog);
  MpbvpSolution guess = linear_guess(0.0);
  guess.phases[0].y.setConstant(0.1);
  ShootingOptions options;
  options.segments_per_phase = 4;
  const ShootingResult r = solve_shooting(problem, guess, options);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kNanDetected);
  CHECK(r.summary.failed_segment == 0);
  CHECK(r.summary.failed_tau == Approx(0.1).margin(1e-6));
  CHECK(contains(r.summary.failure_reason, "NaN"));
  CHECK(contains(r.summary.message, "segment 0 of phase 0"));
}

TEST_CASE("a refused right-hand side gives kEvaluationFailure with the problem's message") {
  const ScalarProblem problem(ScalarProblem::Mode::kRefuseBelow);
  MpbvpSolution guess = linear_guess(0.0);
  // y' = −1 from the guess y = 1 − 1.2τ: segments 0–2 end above 0 (segment 2
  // starts at 0.4 and would reach 0 at τ = 0.9 > 0.75); segment 3 starts at
  // y(0.75) = 0.1 and reaches 0 at τ = 0.85, where rhs() refuses.
  guess.phases[0].y << 1.0, -0.2;
  ShootingOptions options;
  options.segments_per_phase = 4;
  const ShootingResult r = solve_shooting(problem, guess, options);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kEvaluationFailure);
  CHECK(r.summary.failed_segment == 3);
  CHECK(r.summary.failed_tau == Approx(0.85).margin(1e-6));
  CHECK(contains(r.summary.failure_reason, "y must stay positive"));
}

TEST_CASE("CVODES running out of steps gives kIntegratorFailure with its message") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const IndirectMpbvp bvp(ocp);
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(2, 0.0, 1.0);
  g.x.resize(4, 2);
  g.x << 1.0, 1.5, 0.0, 2.5, 0.0, 0.0, 1.0, 0.82;
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  ShootingOptions options;
  options.segments_per_phase = 4;
  options.max_steps = 5;
  const ShootingResult r = solve_shooting(bvp, bvp.make_guess({g}), options);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kIntegratorFailure);
  CHECK(r.summary.failed_segment == 0);
  CHECK(contains(r.summary.failure_reason, "CV_TOO_MUCH_WORK"));
  CHECK(contains(r.summary.failure_reason, "mxstep"));  // CVODES' own text, routed here
}

TEST_CASE("invalid shooting options and guesses give kInvalidInput with a message") {
  const ScalarProblem problem(ScalarProblem::Mode::kRiccati);
  const MpbvpSolution guess = linear_guess(0.0);
  auto status_of = [&](const ShootingOptions& o) { return solve_shooting(problem, guess, o); };

  ShootingOptions o;
  std::string why;
  CHECK(o.validate(&why));

  o.segments_per_phase = 0;
  CHECK_FALSE(o.validate(&why));
  CHECK(why == "segments_per_phase must be at least 1");
  ShootingResult r = status_of(o);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid options: segments_per_phase must be at least 1");

  o = ShootingOptions{};
  o.rtol = 0.0;
  r = status_of(o);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid options: rtol must lie in (0, 1)");

  o = ShootingOptions{};
  o.threads = -2;
  CHECK(status_of(o).summary.message ==
        "invalid options: threads must lie in [0, 1024] (0: one per hardware thread)");

  o = ShootingOptions{};
  o.output_points_per_segment = 1;
  CHECK(status_of(o).summary.message ==
        "invalid options: output_points_per_segment must be at least 2");

  o = ShootingOptions{};
  o.atol = std::nan("");
  CHECK(status_of(o).summary.message == "invalid options: atol must be positive and finite");

  MpbvpSolution bad = guess;
  bad.phases[0].y.resize(2, 2);
  bad.phases[0].y.setZero();
  r = solve_shooting(problem, bad, ShootingOptions{});
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK(contains(r.summary.message, "invalid guess: phase 0: y must be 1 x 2"));
}

TEST_CASE("threads = 0 uses the hardware threads, capped by the segments") {
  const TwoPhaseOscillator problem;
  MpbvpSolution guess;
  for (int k = 0; k < 2; ++k) {
    MpbvpPhaseMesh m;
    m.tau = Eigen::VectorXd::LinSpaced(2, 0.0, 1.0);
    m.y = Eigen::MatrixXd::Zero(2, 2);
    m.y.row(0) << 1.0 - k, -k;
    guess.phases.push_back(m);
  }
  guess.parameters = Eigen::VectorXd::Constant(1, 1.3);
  ShootingOptions options;
  options.segments_per_phase = 1;
  options.threads = 0;
  const ShootingResult r = solve_shooting(problem, guess, options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  CHECK(r.summary.threads >= 1);
  CHECK(r.summary.threads <= 2);
  CHECK(r.solution.parameters(0) == Approx(M_PI / 2).epsilon(1e-10));
}
