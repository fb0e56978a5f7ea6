#include "libopt/problems/lqr/pitch_design.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

using namespace libopt::lqr;

namespace {

// Monic characteristic polynomial [c2, c1, c0] of a 3×3 matrix.
Eigen::Vector3d characteristic(const Eigen::Matrix3d& M) {
  const double c2 = -M.trace();
  const double c1 = 0.5 * (M.trace() * M.trace() - (M * M).trace());
  const double c0 = -M.determinant();
  return {c2, c1, c0};
}

VlmRow row60() { return VlmTable::builtin().rows()[60]; }

}  // namespace

TEST_CASE("the reduced model's regulator matrices") {
  const VlmRow r = row60();
  const Eigen::Matrix3d A = reduced_pitch_A(r);
  CHECK(A == (Eigen::Matrix3d() << 0, 74.3883, 0, 1, 0, 0, 0, -1, 0).finished());
  CHECK(reduced_pitch_B(r) == Eigen::Vector3d(35.9333, 0, 0));
}

TEST_CASE("state feedback and PID gains map onto each other") {
  const PidGains g{16.0, 8.5, 2.4};
  const Eigen::RowVector3d K = state_feedback_from_pid(g);
  CHECK(K == Eigen::RowVector3d(2.4, 16.0, -8.5));
  const PidGains back = pid_from_state_feedback(K);
  CHECK(back.KP == g.KP);
  CHECK(back.KI == g.KI);
  CHECK(back.KD == g.KD);
}

TEST_CASE("the derived closed-loop polynomial is that of A - BK") {
  // s³ + bK_D s² + (bK_P − T_V) s + bK_I, b = −T_δ: checked against det(sI − (A − BK)).
  for (const VlmRow& r : {VlmTable::builtin().rows()[10], row60(), VlmTable::builtin().rows()[82]}) {
    const PidGains g{16.1, 8.6, 2.4};
    const Eigen::Matrix3d closed = reduced_pitch_A(r) - reduced_pitch_B(r) * state_feedback_from_pid(g);
    const Eigen::Vector3d expected = characteristic(closed);
    const Eigen::Vector3d derived = closed_loop_polynomial(r, g);
    CHECK((derived - expected).norm() <= 1e-10 * expected.norm());
  }
}

TEST_CASE("(wn, zeta, alpha) from poles, and the schedule matches the polynomial") {
  // Three real poles: the slowest is −αω_n.
  Eigen::VectorXcd poles(3);
  poles << -81.08, -5.459, -0.703;
  const ClosedLoopShape shape = shape_from_poles(poles);
  CHECK(shape.wn == Approx(std::sqrt(81.08 * 5.459)));
  CHECK(shape.zeta == Approx((81.08 + 5.459) / (2 * std::sqrt(81.08 * 5.459))));
  CHECK(shape.alpha == Approx(0.703 / std::sqrt(81.08 * 5.459)));
  // A complex pair: the real pole is −αω_n whatever its speed.
  Eigen::VectorXcd mixed(3);
  mixed << std::complex<double>(-3, 4), std::complex<double>(-3, -4), -10.0;
  const ClosedLoopShape under = shape_from_poles(mixed);
  CHECK(under.wn == Approx(5.0));
  CHECK(under.zeta == Approx(0.6));
  CHECK(under.alpha == Approx(2.0));
  poles(1) = 0.2;
  CHECK_THROWS_WITH(shape_from_poles(poles), "shape_from_poles: every pole must have Re < 0");

  // Scheduled gains reproduce the shape's polynomial at every row with authority.
  for (const VlmRow& r : VlmTable::builtin().rows()) {
    const auto gains = scheduled_gains(r, shape);
    if (r.T_delta == 0) {
      CHECK_FALSE(gains.has_value());
      continue;
    }
    REQUIRE(gains.has_value());
    const Eigen::Vector3d p = closed_loop_polynomial(r, *gains);
    CHECK((p - shape_polynomial(shape)).norm() <= 1e-12 * shape_polynomial(shape).norm());
  }
}

TEST_CASE("the printed eq. 3.2.7 (T_V/U in K_P) does not give the design polynomial") {
  // At max q the typo changes K_P by T_V(1 − 1/U)/b ≈ 2 — far beyond 1 %.
  const VlmRow r = row60();
  const ClosedLoopShape shape{21.04, 2.057, 0.0334};
  const PidGains derived = *scheduled_gains(r, shape);
  const double printed_KP =
      (shape.wn * shape.wn * (1 + 2 * shape.zeta * shape.alpha) + r.T_V / r.U) / -r.T_delta;
  CHECK(derived.KP == Approx(16.08).epsilon(2e-3));
  CHECK(std::abs(printed_KP - derived.KP) > 1.9);
}

TEST_CASE("the schedule reports rows without authority and holds gains past them") {
  const ClosedLoopShape shape{21.04, 2.057, 0.0334};
  const auto schedule = gain_schedule(VlmTable::builtin(), shape);
  REQUIRE(schedule.size() == 84);
  CHECK_FALSE(schedule[0].has_authority);
  CHECK_FALSE(schedule[83].has_authority);
  CHECK(schedule[1].has_authority);
  const PidGains at_end = interpolate_gains(schedule, 83.0);
  CHECK(at_end.KP == schedule[82].gains.KP);  // held: no division by T_δ = 0
  const PidGains at_start = interpolate_gains(schedule, 0.0);
  CHECK(at_start.KD == schedule[1].gains.KD);
  const PidGains mid = interpolate_gains(schedule, 60.5);
  CHECK(mid.KI == Approx(0.5 * (schedule[60].gains.KI + schedule[61].gains.KI)));
  CHECK_THROWS_WITH(interpolate_gains({GainSchedulePoint{}}, 1.0),
                    "interpolate_gains: no row has control authority");
}
