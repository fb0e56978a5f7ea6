// Minimum-time double integrator x'' = u, |u| ≤ 1, from (1, 0) to (0, 0):
// u = −1 on [0, 1], +1 on [1, 2] (closed form: t_s = 1, t_f = 2).
#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/multi_arc.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/shooting.h"
#include "libopt/solve.h"
#include "multi_arc_problems.h"

using namespace libopt;
using namespace multi_arc_test;

namespace {

Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

OcpProblem min_time_problem() {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "flight";
  o.control_lower = Eigen::VectorXd::Constant(1, -1.0);
  o.control_upper = Eigen::VectorXd::Constant(1, 1.0);
  ocp.add_phase(make_phase(DoubleIntegrator{}), o);
  ocp.set_event(0, make_event(FixedState{vec2(1.0, 0.0), true}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(FixedState{vec2(0.0, 0.0), false}), EventTime::free_time(2.6, 0.1, 10.0));
  return ocp;
}

// States linear between the ends, costates constant (nothing of the answer).
Guess rough_guess(const OcpProblem& ocp) {
  Guess g;
  GuessPhase p;
  p.tau = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  p.x.resize(2, 11);
  p.lambda.resize(2, 11);
  // Element by element: GCC 12 warns (-Wstringop-overread, a false
  // positive in Eigen's SSE store) on a fixed-size Vector2d assigned to a column.
  for (int j = 0; j < 11; ++j) {
    p.x(0, j) = 1.0 - p.tau(j);
    p.x(1, j) = 0.0;
  }
  p.lambda.setConstant(0.5);
  g.phases.push_back(p);
  (void)ocp;
  return g;
}

}  // namespace

TEST_CASE("multi-arc: minimum-time double integrator, bang-bang with one switch", "[multi_arc][bang]") {
  const OcpProblem ocp = min_time_problem();
  const MultiArcProblem ma(ocp, {ArcPlan{0, 0, {ArcKind::kLowerBound, ArcKind::kUpperBound}, {0.7}}});
  REQUIRE(ma.num_arcs() == 2);
  const IndirectMpbvp bvp(ma.expanded(), ma.indirect_options());
  const MpbvpSolution start = indirect_guess(bvp, ma.split(rough_guess(ocp)));
  CollocationOptions co;
  co.residual_tolerance = 1e-10;
  const CollocationResult c = solve_collocation(bvp, start, co);
  REQUIRE(c.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(c.solution);
  CHECK(std::abs(tr.event_times(1) - 1.0) < 1e-10);
  CHECK(std::abs(tr.event_times(2) - 2.0) < 1e-10);
  // The switching function vanishes at the switch and has the bang signs.
  const ArcConditions arcs = ma.check(tr);
  REQUIRE(arcs.ok);
  CHECK(arcs.bang_sign < 1e-10);
  CHECK(!arcs.has_singular);
  // Merged back into the original phase: both sides of the switch.
  const OcpTrajectory merged = ma.merge(tr);
  REQUIRE(merged.phases.size() == 1);
  CHECK(merged.phases[0].u(0, 0) == -1.0);
  CHECK(merged.phases[0].u(0, merged.phases[0].u.cols() - 1) == 1.0);

  SECTION("multiple shooting from the collocation solution") {
    ShootingOptions so;
    so.segments_per_phase = 4;
    const ShootingResult s = solve_shooting(bvp, c.solution, so);
    REQUIRE(s.summary.status == Status::kConverged);
    const OcpTrajectory ts = bvp.trajectory(s.solution);
    CHECK(std::abs(ts.event_times(1) - 1.0) < 1e-10);
    CHECK(std::abs(ts.event_times(2) - 2.0) < 1e-10);
  }
}

TEST_CASE("multi-arc: plans that do not fit are refused", "[multi_arc]") {
  const OcpProblem ocp = min_time_problem();
  CHECK_THROWS_WITH(MultiArcProblem(ocp, {ArcPlan{0, 0, {ArcKind::kLowerBound, ArcKind::kUpperBound}, {}}}),
                    Catch::Contains("one switching time"));
  // A singular arc needs the switching derivatives of make_switching_phase.
  CHECK_THROWS_WITH(MultiArcProblem(ocp, {ArcPlan{0, 0, {ArcKind::kLowerBound, ArcKind::kSingular}, {0.5}}}),
                    Catch::Contains("make_switching_phase"));
}

TEST_CASE("multi-arc: libopt::solve (kAuto, no guess) on the minimum-time double integrator", "[multi_arc][bang][solve]") {
  const SolveResult r = solve(min_time_problem());
  INFO(r.message << "\n" << r.full_report());
  REQUIRE(r.verified);
  CHECK(r.method == "multi-arc collocation");
  REQUIRE(r.arcs.size() == 2);
  CHECK(r.arcs[0].kind == ArcKind::kLowerBound);
  CHECK(r.arcs[1].kind == ArcKind::kUpperBound);
  CHECK(std::abs(r.arcs[0].t_end - 1.0) < 1e-8);
  CHECK(std::abs(r.trajectory.event_times(1) - 2.0) < 1e-8);
  CHECK(std::abs(r.objective - 2.0) < 1e-8);
  WARN("solve() double integrator: errors t_s " << r.arcs[0].t_end - 1.0 << ", t_f "
                                                << r.trajectory.event_times(1) - 2.0 << "; wall " << r.wall_time_s
                                                << " s");
}
