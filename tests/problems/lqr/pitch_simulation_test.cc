#include "libopt/problems/lqr/pitch_simulation.h"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

using namespace libopt::lqr;

namespace {

constexpr double kDeg = M_PI / 180;

ScheduledPitchLoop make_loop(PitchScenario scenario = {}) {
  const ClosedLoopShape shape{21.04, 2.057, 0.0334};
  return ScheduledPitchLoop(VlmTable::builtin(), gain_schedule(VlmTable::builtin(), shape), scenario,
                            ActuatorModel());
}

}  // namespace

TEST_CASE("default scenario: 1 deg ramp over 10-20 s, 10 m/s (1 - cos) gust at 60 s") {
  const PitchScenario s;
  CHECK(s.theta_ref_rad(5) == 0.0);
  CHECK(s.theta_ref_rad(15) == Approx(0.5 * kDeg));
  CHECK(s.theta_ref_rad(30) == Approx(1.0 * kDeg));
  CHECK(s.gust_mps(58.9) == 0.0);
  CHECK(s.gust_mps(60.0) == Approx(10.0));
  CHECK(s.gust_mps(60.5) == Approx(5.0));
  CHECK(s.gust_mps(61.1) == 0.0);
  CHECK(s.pitch_programme_rad(0) == Approx(90 * kDeg));
  CHECK(s.pitch_programme_rad(83) == Approx(40 * kDeg));
  const auto b = s.breakpoints();
  for (double t : {10.0, 20.0, 59.0, 61.0}) CHECK(std::count(b.begin(), b.end(), t) == 1);
  PitchScenario bad;
  bad.ramp_end_s = 5;
  CHECK_THROWS_WITH(bad.validate(), "pitch scenario: ramp_end_s must be after ramp_start_s");
}

TEST_CASE("the time-varying pitch model of eq. 2.6.4 with controller and actuator") {
  PitchScenario calm;
  calm.gust_peak_mps = 0;
  calm.ramp_deg = 0;
  const ScheduledPitchLoop loop = make_loop(calm);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kPitchStateSize), dx;
  // The reference trajectory itself is an equilibrium of the deviation model.
  REQUIRE(loop.rhs(30, x, dx));
  CHECK(dx.isZero());
  // One state at a time against the equations, at a table row (t = 60 s).
  const VlmRow c = VlmTable::builtin().rows()[60];
  const PidGains g = interpolate_gains(gain_schedule(VlmTable::builtin(), {21.04, 2.057, 0.0334}), 60);
  x << 2.0, 0.01, 0.002, 0.003, 0.001;
  REQUIRE(loop.rhs(60, x, dx));
  const double alpha = x(kW) / c.U;
  const double gcos = c.g * std::cos(calm.pitch_programme_rad(60));
  CHECK(dx(kW) == Approx(-c.A_V * alpha + c.U * x(kQ) - gcos * x(kTheta) + c.A_delta * x(kDeflection)));
  CHECK(dx(kQ) == Approx(c.T_V * alpha - c.T_Omega * x(kQ) - c.T_delta * x(kDeflection)));
  CHECK(dx(kTheta) == x(kQ));
  CHECK(dx(kIntegral) == -x(kTheta));
  const double commanded = -g.KP * x(kTheta) + g.KI * x(kIntegral) - g.KD * x(kQ);
  CHECK(dx(kDeflection) == Approx(28 * (commanded - x(kDeflection))));
  // A command beyond 3° is limited before the actuator.
  x << 0, 0, -1.0, 0, 0;
  REQUIRE(loop.rhs(60, x, dx));
  CHECK(dx(kDeflection) == Approx(28 * 3 * kDeg));
  // At lift-off U = 0: the angle of attack is undefined, the model says so.
  CHECK_FALSE(loop.rhs(0, x, dx));
}

TEST_CASE("breakpoints: every table row and the scenario's kinks") {
  const auto b = make_loop().breakpoints();
  CHECK(std::is_sorted(b.begin(), b.end()));
  for (double t : {0.0, 1.0, 59.0, 60.0, 61.0, 83.0}) CHECK(std::count(b.begin(), b.end(), t) == 1);
}

TEST_CASE("reduced step model: the PID law on theta'' = T_V theta - T_delta delta") {
  const VlmRow r = VlmTable::builtin().rows()[60];
  const PidGains g{16.0, 8.6, 2.4};
  const auto f = reduced_step_rhs(r, g);
  Eigen::VectorXd x(3), dx(3);
  x << 0.1, 0.5, 0.2;
  REQUIRE(f(0, x, dx));
  const double delta = g.KP * (1 - 0.5) + g.KI * 0.2 - g.KD * 0.1;
  CHECK(dx(0) == Approx(r.T_V * 0.5 - r.T_delta * delta));
  CHECK(dx(1) == 0.1);
  CHECK(dx(2) == 0.5);
}
