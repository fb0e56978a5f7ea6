// The minimum-violation form (libopt/relaxation.h) solved by the direct and
// the indirect path, against its closed form (tests/common/double_integrator.h).
#include <catch2/catch.hpp>

#include "double_integrator.h"
#include "libopt/indirect.h"
#include "libopt/relaxation.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {
const Eigen::Vector2d kTarget(1.0, -0.5), kScale(2.0, 0.5);
constexpr double kWeight = 0.05;
}  // namespace

TEST_CASE("relaxation: direct and indirect reach the closed-form closest state") {
  const OcpProblem relaxed =
      relax_event_constraints(testing::make_double_integrator(kTarget, kScale), 1, {}, kWeight);
  const Eigen::Vector2d expected = testing::relaxed_final_state(kTarget, kScale, kWeight);
  // The weight is large enough that the miss is well above the tolerances.
  REQUIRE((expected - kTarget).norm() > 0.05);

  DirectOptions d;
  d.nodes = 11;
  const DirectResult direct = solve_direct(relaxed, nullptr, d);
  INFO(direct.summary.full_report());
  REQUIRE(direct.status == Status::kConverged);
  const Eigen::MatrixXd& x = direct.phases[0].x;
  CHECK(x(0, x.cols() - 1) == Approx(expected(0)).margin(1e-7));
  CHECK(x(1, x.cols() - 1) == Approx(expected(1)).margin(1e-7));

  IndirectMpbvp bvp(relaxed);
  const CollocationResult indirect = solve_collocation(bvp, to_indirect_guess(bvp, direct));
  INFO(indirect.summary.full_report());
  REQUIRE(indirect.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(indirect.solution);
  const Eigen::MatrixXd& xi = tr.phases[0].x;
  CHECK(xi(0, xi.cols() - 1) == Approx(expected(0)).margin(1e-7));
  CHECK(xi(1, xi.cols() - 1) == Approx(expected(1)).margin(1e-7));
}

TEST_CASE("relaxation: an unreachable target gives the closest reachable state") {
  // With |u| <= 1 and unit time, x(1) = (1, 0) is out of reach (at most
  // x1 = 1/4 arriving at rest). The constrained NLP is infeasible; the
  // relaxed one ends short of the target with a positive miss.
  OcpProblem ocp;
  PhaseOptions bounded;
  bounded.control_lower = Eigen::VectorXd::Constant(1, -1.0);
  bounded.control_upper = Eigen::VectorXd::Constant(1, 1.0);
  ocp.add_phase(make_phase(testing::DoubleIntegrator{}), bounded);
  ocp.set_event(0, make_event(testing::StartAtRest{}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(testing::ReachState{Eigen::Vector2d(1.0, 0.0)}), EventTime::fixed(1.0));
  DirectOptions d;
  d.nodes = 21;
  d.mesh_refinement = false;
  const DirectResult hard = solve_direct(ocp, nullptr, d);
  CHECK(hard.status == Status::kInfeasible);

  const DirectResult soft = solve_direct(relax_event_constraints(ocp, 1, {}, 1e-6), nullptr, d);
  INFO(soft.summary.full_report());
  REQUIRE(soft.status == Status::kConverged);
  const Eigen::MatrixXd& x = soft.phases[0].x;
  const Eigen::Vector2d end = x.col(x.cols() - 1);
  // Full thrust all the way is the closest in this metric: x(1) = (1/2, 1)
  // misses by |(−1/2, 1)|² = 1.25, while any arrival at rest misses by
  // at least (3/4)² = 0.5625 — the optimum lies between, on the boundary
  // of the reachable set (u = ±1 almost everywhere).
  const double miss = (end - Eigen::Vector2d(1.0, 0.0)).squaredNorm();
  CHECK(miss > 0.3);
  CHECK(miss < 0.5625);
  CHECK(soft.phases[0].u.cwiseAbs().maxCoeff() == Approx(1.0).margin(1e-6));
}
