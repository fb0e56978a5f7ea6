// The Lagrange closed form on Tewari 8.5 and 8.6 (expected optima of docs/stage-mass.md).
#include "libopt/problems/stage_mass/lagrange.h"

#include <catch2/catch.hpp>

#include "cases.h"

using namespace libopt::stage_mass;
using libopt::Status;

TEST_CASE("two stages, beta2 = 1.5 and 1.75: interior optima") {
  struct Expected { double beta2; double l1, l2, lt; };
  for (const Expected& e : {Expected{1.5, 0.20373897, 0.04992768, 0.01017221},
                            Expected{1.75, 0.42612142, 0.04969393, 0.02117565}}) {
    const LagrangeResult r = solve_lagrange(stage_mass_test::two_stage(e.beta2));
    INFO("beta2 = " << e.beta2 << ": " << r.solution.brief_report());
    REQUIRE(r.solution.status == Status::kConverged);
    CHECK(r.interior.feasible);
    CHECK(r.solution.active_bounds.empty());
    CHECK(r.solution.lambda[0] == Approx(e.l1).margin(5e-9));
    CHECK(r.solution.lambda[1] == Approx(e.l2).margin(5e-9));
    CHECK(r.solution.lambda_T == Approx(e.lt).margin(5e-9));
    CHECK(delta_v_mps(stage_mass_test::two_stage(e.beta2), r.solution.lambda) == Approx(9500).epsilon(1e-14));
  }
}

TEST_CASE("three stages: the interior point is infeasible and stage 0 vanishes") {
  const LagrangeResult r = solve_lagrange(stage_mass_test::three_stage());
  INFO(r.solution.brief_report());
  CHECK_FALSE(r.interior.feasible);
  CHECK(r.interior.lambda[0] > 1);
  REQUIRE(r.solution.status == Status::kConverged);
  CHECK(r.solution.active_bounds == std::vector<int>{0});
  CHECK(r.solution.lambda[0] == 1.0);
  CHECK(r.solution.lambda_T == Approx(0.035020).margin(5e-7));
  CHECK(r.reduced.feasible);
  CHECK(r.solution.reduced_lambda.size() == 2);
  // The reduced problem solved on its own gives the same answer.
  const LagrangeResult alone = solve_lagrange(reduced_problem(stage_mass_test::three_stage(), {0}));
  CHECK(alone.solution.active_bounds.empty());
  CHECK(alone.solution.lambda[0] == Approx(r.solution.lambda[1]).margin(1e-14));
  CHECK(alone.solution.lambda[1] == Approx(r.solution.lambda[2]).margin(1e-14));
}

TEST_CASE("one stage: lambda from the rocket equation directly") {
  const StagingProblem p{{3000.0}, {0.1}, 4000.0, 100.0};
  const LagrangeResult r = solve_lagrange(p);
  REQUIRE(r.solution.status == Status::kConverged);
  CHECK(r.solution.lambda[0] == Approx((std::exp(-4000.0 / 3000.0) - 0.1) / 0.9).epsilon(1e-13));
}

TEST_CASE("Lagrange passes problem-check statuses through") {
  StagingProblem p = stage_mass_test::two_stage(1.5);
  p.delta_v_mps = 20000;
  const LagrangeResult r = solve_lagrange(p);
  CHECK(r.solution.status == Status::kUnreachable);
  CHECK(r.solution.max_delta_v_mps == Approx(14033.9).margin(0.05));
  CHECK(r.solution.message.rfind("required delta-v 20000.0 m/s is not reachable", 0) == 0);
  p.delta_v_mps = -1;
  CHECK(solve_lagrange(p).solution.status == Status::kInvalidInput);
  CHECK_THROWS_WITH(lagrange_stationary_point(p), "required delta-v must be positive (got -1 m/s)");
}
