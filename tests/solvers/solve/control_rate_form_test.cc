// The rate form of a statement (libopt/control_rate.h: with_control_rates,
// to_control_rate_guess, from_control_rates) on the double integrator
// x1' = x2, x2' = u, min ∫ u²/2, x(0) = 0, x(1) = (1, 0): u* = 6 − 12 t,
// J* = 6. With the control a state and weight c (du/dt)² added, the answer
// moves by O(c).
#include <catch2/catch.hpp>

#include <cmath>

#include "double_integrator.h"
#include "libopt/control_rate.h"
#include "libopt/solve.h"

using namespace libopt;

TEST_CASE("with_control_rates: the double integrator's control as a state, solved and mapped back",
          "[solve][control_rate]") {
  const OcpProblem problem = testing::make_double_integrator(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  const std::vector<int> control = {0};
  const OcpProblem rate_form = with_control_rates(problem, control, 1e-6);
  REQUIRE(rate_form.validate().empty());
  REQUIRE(rate_form.num_states(0) == 3);
  CHECK(rate_form.phase_options(0).state_names.back() == "u0");
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  // The original's direct optimum, as the rate form's start.
  const SolveResult plain = solve(problem, o);
  REQUIRE(plain.verified);
  const Guess guess = to_control_rate_guess(problem, control, to_guess(problem, plain.trajectory));
  REQUIRE(guess.validate(rate_form).empty());
  CHECK(guess.phases[0].x.rows() == 3);
  CHECK(guess.nu.empty());
  const SolveResult r = solve(rate_form, o, &guess);
  INFO(r.full_report());
  REQUIRE(r.verified);
  // J' = J + c ∫ (du/dt)² ≈ 6 + 144 c.
  CHECK(r.objective == Approx(6.0 + 144e-6).epsilon(1e-5));
  const OcpTrajectory back = from_control_rates(problem, control, r.trajectory);
  const PhaseTrajectory& p = back.phases[0];
  REQUIRE(p.x.rows() == 2);
  REQUIRE(p.u.rows() == 1);
  CHECK(p.H.size() == 0);
  for (Eigen::Index j = 0; j < p.t.size(); ++j)
    if (p.t(j) > 0.1 && p.t(j) < 0.9) CHECK(std::abs(p.u(0, j) - (6.0 - 12.0 * p.t(j))) < 1e-2);
}

TEST_CASE("with_control_rates and its conversions refuse what does not fit", "[solve][control_rate]") {
  const OcpProblem problem = testing::make_double_integrator(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  CHECK_THROWS_AS(with_control_rates(problem, {}, 1e-3), std::invalid_argument);
  CHECK_THROWS_AS(with_control_rates(problem, {1}, 1e-3), std::invalid_argument);
  CHECK_THROWS_AS(with_control_rates(problem, {0}, -1.0), std::invalid_argument);
  Guess no_controls;
  no_controls.phases.resize(1);
  no_controls.phases[0].tau = Eigen::VectorXd::LinSpaced(3, 0.0, 1.0);
  no_controls.phases[0].x = Eigen::MatrixXd::Zero(2, 3);
  CHECK_THROWS_AS(to_control_rate_guess(problem, {0}, no_controls), std::invalid_argument);
  // A phase without a rated control passes through unchanged.
  const OcpProblem same = with_control_rates(problem, {-1}, 1e-3);
  CHECK(same.num_states(0) == 2);
}
