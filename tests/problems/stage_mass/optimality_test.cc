#include "libopt/problems/stage_mass/optimality.h"

#include <catch2/catch.hpp>

#include "cases.h"
#include "libopt/problems/stage_mass/lagrange.h"

using namespace libopt::stage_mass;

TEST_CASE("the KKT check accepts the optimum and rejects other points") {
  const StagingProblem p = stage_mass_test::two_stage(1.5);
  const std::vector<double> opt = solve_lagrange(p).solution.lambda;
  const OptimalityReport good = check_optimality(p, opt);
  CHECK(good.satisfied);
  CHECK(good.active_bounds.empty());
  CHECK(good.stationarity_residual < 1e-12);
  CHECK(good.multiplier_s_per_m > 0);

  // Feasible (on the Δv constraint) but not stationary: move along it.
  const StationaryPoint s = lagrange_stationary_point(p);
  OptimalityReport off = check_optimality(p, {s.lambda[0] * 1.01, s.lambda[1]});
  CHECK_FALSE(off.satisfied);
  CHECK(off.message.rfind("delta-v equation not met", 0) == 0);
}

TEST_CASE("a stage held at lambda = 1 that should exist has a negative bound multiplier") {
  // In the two-stage problem both stages are needed: removing stage 0 and
  // meeting Δv with stage 1 alone is feasible but not optimal.
  const StagingProblem p = stage_mass_test::two_stage(1.75);
  const StagingProblem r = reduced_problem(p, {0});
  const double l1 = solve_lagrange(r).solution.lambda[0];
  const OptimalityReport report = check_optimality(p, {1.0, l1});
  CHECK_FALSE(report.satisfied);
  REQUIRE(report.active_bounds == std::vector<int>{0});
  CHECK(report.bound_multiplier[0] < 0);
  CHECK(report.message.find("stage 0 is held at lambda = 1 but its bound multiplier") == 0);
}

TEST_CASE("the three-stage optimum has a positive multiplier on stage 0's bound") {
  const StagingProblem p = stage_mass_test::three_stage();
  const OptimalityReport report = check_optimality(p, solve_lagrange(p).solution.lambda);
  CHECK(report.satisfied);
  REQUIRE(report.active_bounds == std::vector<int>{0});
  CHECK(report.bound_multiplier[0] > 0);
}
