// solve()'s control-rate form (SolveOptions::control_rate_weights) on a
// path-constrained arc: the minimum-time double integrator
//   x' = v, v' = u, |u| ≤ 1, v ≤ v_max,  x(0) = v(0) = 0 → x(T) = 1, v(T) = 0,
// whose optimum is u = 1 until v = v_max (t = v_max), u = 0 on the
// constrained arc, u = −1 for the last v_max:
//   T = 1 / v_max + v_max   (v_max = 0.3: T = 3.6333…).
#include <catch2/catch.hpp>

#include <cmath>

#include "double_integrator.h"
#include "libopt/solve.h"

using namespace libopt;

namespace {

constexpr double kVmax = 0.3;

struct MinimumTime : testing::DoubleIntegrator {
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return T(1.0);
  }
  int num_path_constraints() const { return 1; }
  template <class T>
  void path_constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& g) const {
    g(0) = (x(1) - kVmax) / kVmax;
  }
};

OcpProblem min_time_with_speed_limit() {
  OcpProblem ocp;
  PhaseOptions o;
  o.state_names = {"x", "v"};
  o.control_names = {"u"};
  o.control_lower = Eigen::VectorXd::Constant(1, -1.0);
  o.control_upper = Eigen::VectorXd::Constant(1, 1.0);
  ocp.add_phase(make_phase(MinimumTime{}), o);
  ocp.set_event(0, make_event(testing::StartAtRest{}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(testing::ReachState{Eigen::Vector2d(1.0, 0.0)}), EventTime::free_time(3.0, 1.0, 10.0),
                {"target", {}});
  return ocp;
}

}  // namespace

// The plain direct optimum's control rings on the arc; its re-simulation
// is off by 6.7e-4 of the state scale (over verify's 1e-4), so solve()
// continues in the rate form, which verifies at both default weights.
// Measured bias T − T*: 6.21e-3 at weight 1e-3, 2.89e-4 continued to 1e-5
// (a factor 21.5 over two decades: O(w^(2/3)), the bang–arc corners
// smoothed over a time ~ w^(1/3)).
TEST_CASE("solve: a ringing path-constrained direct optimum is verified in the control-rate form",
          "[solve][control_rate]") {
  const OcpProblem problem = min_time_with_speed_limit();
  const double exact = 1.0 / kVmax + kVmax;
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  const SolveResult r = solve(problem, o);
  INFO(r.full_report());
  REQUIRE(r.verified);
  CHECK(r.method == "direct (control-rate form)");
  REQUIRE(r.steps.size() >= 2);
  CHECK(r.steps[0].method == "direct");
  CHECK(r.steps[1].status == Status::kUnverified);  // the ringing optimum's verification
  // The answer at weight 1e-3, as stated (the penalty taken off).
  CHECK(r.objective == Approx(3.6395463).epsilon(1e-6));
  CHECK(r.objective > exact);
  // J as stated is T itself: the penalty's removal checked against the final time.
  const PhaseTrajectory& p = r.trajectory.phases.back();
  CHECK(p.t(p.t.size() - 1) == Approx(r.objective).epsilon(1e-6));
  // Continued further, the bias falls as w^(2/3).
  o.control_rate_weights = {1e-2, 1e-3, 1e-4, 1e-5};
  const SolveResult fine = solve(problem, o);
  REQUIRE(fine.verified);
  CHECK(fine.objective - exact == Approx(2.887e-4).epsilon(0.02));
  // Off: the unverified direct optimum is the answer.
  o.control_rate_weights.clear();
  const SolveResult off = solve(problem, o);
  CHECK_FALSE(off.verified);
  CHECK(off.method == "direct");
  // Weights must be positive.
  o.control_rate_weights = {1e-3, -1.0};
  CHECK(solve(problem, o).status == Status::kInvalidInput);
}
