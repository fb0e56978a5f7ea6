// libopt::closest_reachable: the minimum-violation evidence that a target
// cannot be reached, on the double integrator x1' = x2, x2' = u from rest,
// t ∈ [0, 1], target x(1) = x_f (tests/common/double_integrator.h).
#include <catch2/catch.hpp>

#include <cmath>

#include "double_integrator.h"
#include "libopt/reachability.h"

using namespace libopt;

namespace {

SolveOptions direct_options() {
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  return o;
}

// closest_reachable of the final event with objective weight w (direct).
Reachability closest_final(const OcpProblem& ocp, double w) {
  ReachabilityOptions ro;
  ro.objective_weight = w;
  return closest_reachable(ocp, 1, direct_options(), nullptr, ro);
}

// The closest point of the |u| ≤ a reachable set to (x_f, 0): on its
// boundary, reached by u = a on [0, s] and −a on [s, 1]; x1(1) =
// a(−s² + 2s − ½), x2(1) = a(2s − 1). Golden-section search over s.
Eigen::Vector2d closest_bang_bang(double a, double x_f) {
  auto final_state = [a](double s) { return Eigen::Vector2d(a * (-s * s + 2 * s - 0.5), a * (2 * s - 1)); };
  auto distance = [&](double s) { return (final_state(s) - Eigen::Vector2d(x_f, 0.0)).squaredNorm(); };
  const double g = (std::sqrt(5.0) - 1) / 2;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double s1 = hi - g * (hi - lo), s2 = lo + g * (hi - lo);
    if (distance(s1) < distance(s2))
      hi = s2;
    else
      lo = s1;
  }
  return final_state(0.5 * (lo + hi));
}

}  // namespace

TEST_CASE("closest_reachable: a reachable target is reported reachable, its miss the O(w) closed form",
          "[solve][reachability]") {
  const Eigen::Vector2d target(0.1, 0.0), scale(1.0, 1.0);
  const OcpProblem ocp = testing::make_double_integrator(target, scale);
  const double w = 1e-4;
  const Reachability r = closest_final(ocp, w);
  INFO(r.message << "\n" << r.closest.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK(r.reachable);
  // x(1) = (wI + G W)⁻¹ G W x_f: the miss is −w G⁻¹ x_f to first order (1.2e-4).
  const Eigen::Vector2d expected = testing::relaxed_final_state(target, scale, w) - target;
  REQUIRE(r.miss.size() == 2);
  CHECK(std::abs(r.miss(0) - expected(0)) < 1e-8);
  CHECK(std::abs(r.miss(1) - expected(1)) < 1e-8);
  CHECK(r.max_scaled_miss == Approx(std::abs(expected(0))).epsilon(1e-4));
  CHECK(r.worst == 0);
  // The closest trajectory fits the original problem: event_constraints on it.
  CHECK((event_constraints(ocp, r.closest.trajectory, 1) - r.miss).norm() < 1e-15);
}

TEST_CASE("closest_reachable: with |u| <= 0.1 the target x1(1) = 1 is out of reach; the miss is the set's distance",
          "[solve][reachability]") {
  OcpProblem ocp = testing::make_double_integrator(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  {
    // The same statement with bounded control.
    OcpProblem bounded;
    PhaseOptions steer = ocp.phase_options(0);
    steer.control_lower = Eigen::VectorXd::Constant(1, -0.1);
    steer.control_upper = Eigen::VectorXd::Constant(1, 0.1);
    bounded.add_phase(ocp.phase_model(0), steer);
    for (int e = 0; e < 2; ++e)
      bounded.set_event(e, ocp.event_model(e), ocp.event_time(e), ocp.event_options(e));
    ocp = bounded;
  }
  const Reachability r = closest_final(ocp, 1e-6);
  INFO(r.message << "\n" << r.closest.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK_FALSE(r.reachable);
  // (0.049245, 0.082620), switch at s = 0.91310. The direct solution
  // smears the switch over one interval (measured: x1 off by 2.6e-5, x2 by
  // 3.0e-4 at the default mesh, hardly better on 201 nodes).
  const Eigen::Vector2d closest = closest_bang_bang(0.1, 1.0);
  CHECK(std::abs(r.miss(0) - (closest(0) - 1.0)) < 1e-4);
  CHECK(std::abs(r.miss(1) - closest(1)) < 5e-4);
  CHECK(r.max_scaled_miss == Approx(1.0 - closest(0)).epsilon(1e-4));
  CHECK(r.message.find("unreachable") != std::string::npos);
}

TEST_CASE("closest_reachable and event_constraints refuse what they cannot do", "[solve][reachability]") {
  const OcpProblem ocp = testing::make_double_integrator(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  CHECK_THROWS_AS(closest_reachable(ocp, 2, direct_options()), std::invalid_argument);
  ReachabilityOptions bad;
  bad.miss_tolerance = NAN;
  CHECK_THROWS_AS(closest_reachable(ocp, 1, direct_options(), nullptr, bad), std::invalid_argument);
  CHECK_THROWS_AS(event_constraints(ocp, OcpTrajectory{}, 1), std::invalid_argument);
}
