#include <stdexcept>

#include <catch2/catch.hpp>

#include "double_integrator.h"
#include "libopt/derivative_check.h"
#include "libopt/relaxation.h"

using namespace libopt;

namespace {
const Eigen::Vector2d kTarget(1.0, -0.5), kScale(2.0, 0.5);
}

TEST_CASE("relaxation: relaxed constraints leave the event and enter its cost") {
  const OcpProblem ocp = testing::make_double_integrator(kTarget, kScale);
  const OcpProblem relaxed = relax_event_constraints(ocp, 1, {0}, 1e-2);
  REQUIRE(relaxed.validate().empty());
  CHECK(relaxed.event(1).num_constraints() == 1);
  CHECK(relaxed.event(1).has_cost());
  CHECK(relaxed.constraint_scale(1)(0) == kScale(1));
  CHECK(relaxed.cost_scale() == Approx(100.0));
  CHECK(relaxed.event(0).num_constraints() == 2);  // other events untouched

  // At x(1) = (3, 1): the kept row is ψ_1 = 1.5, the scaled penalty
  // ½ (2/2)² = 0.5, i.e. 0.5 · cost_scale in the physical cost.
  EventEvaluation e;
  const Eigen::VectorXd none(0), xm = Eigen::Vector2d(3.0, 1.0);
  relaxed.event(1).evaluate(1.0, xm, none, none, DerivativeOrder::kValue, 1.0, nullptr, &e);
  REQUIRE(e.psi.size() == 1);
  CHECK(e.psi(0) == Approx(1.5));
  CHECK(e.phi / relaxed.cost_scale() == Approx(0.5));
}

TEST_CASE("relaxation: the relaxed event's derivatives match finite differences") {
  const OcpProblem ocp = testing::make_double_integrator(kTarget, kScale);
  for (const std::vector<int>& which : {std::vector<int>{}, std::vector<int>{1}}) {
    const OcpProblem relaxed = relax_event_constraints(ocp, 1, which, 1e-3);
    const Eigen::VectorXd none(0), xm = Eigen::Vector2d(0.3, 0.8);
    const Eigen::VectorXd nu = Eigen::VectorXd::Constant(relaxed.event(1).num_constraints(), 0.7);
    const DerivativeCheck c = check_event_derivatives(relaxed.event(1), 1.0, xm, none, none, 1.3, nu);
    INFO(c.worst);
    CHECK(c.entries > 0);
    CHECK(c.max_error < 1e-6);
  }
}

TEST_CASE("relaxation: bad requests are refused with a message") {
  const OcpProblem ocp = testing::make_double_integrator(kTarget, kScale);
  CHECK_THROWS_WITH(relax_event_constraints(ocp, 2), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(relax_event_constraints(ocp, 1, {2}), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(relax_event_constraints(ocp, 1, {0, 0}), Catch::Contains("twice"));
  CHECK_THROWS_WITH(relax_event_constraints(ocp, 1, {}, 0.0), Catch::Contains("positive"));
  CHECK_THROWS_WITH(relax_event_constraints(ocp, 1, {}, NAN), Catch::Contains("positive"));
  OcpProblem incomplete;
  incomplete.add_phase(make_phase(testing::DoubleIntegrator{}));
  CHECK_THROWS_WITH(relax_event_constraints(incomplete, 1), Catch::Contains("invalid problem"));
}
