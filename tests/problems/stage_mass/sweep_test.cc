// The semi-analytic sweep against the Lagrange closed form.
#include "libopt/problems/stage_mass/sweep.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "cases.h"
#include "libopt/problems/stage_mass/lagrange.h"

using namespace libopt::stage_mass;
using libopt::Status;

namespace {

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

}  // namespace

TEST_CASE("two-stage sweeps refine to the Lagrange optimum") {
  for (double beta2 : {1.5, 1.75}) {
    const StagingProblem p = stage_mass_test::two_stage(beta2);
    const SweepResult s = solve_sweep(p);
    INFO("beta2 = " << beta2 << ": " << s.solution.brief_report());
    REQUIRE(s.solution.status == Status::kConverged);
    REQUIRE(s.levels.size() == 1);
    CHECK(s.levels[0].samples.size() == 201);
    CHECK(s.levels[0].stationary_feasible);
    CHECK_FALSE(s.levels[0].best_feasible_on_edge);
    CHECK(s.solution.active_bounds.empty());
    const LagrangeResult l = solve_lagrange(p);
    CHECK(max_difference(s.solution.lambda, l.solution.lambda) < 1e-10);
    CHECK(std::fabs(s.solution.lambda_T - l.solution.lambda_T) < 1e-12);
    // The grid alone is coarse: its best point is close, not exact.
    const SweepSample& best = s.levels[0].samples[s.levels[0].best_feasible_sample];
    CHECK(std::fabs(best.lambda_T - l.solution.lambda_T) < 1e-3 * l.solution.lambda_T);
  }
}

TEST_CASE("three-stage sweep detects the active bound and solves the reduced problem") {
  const StagingProblem p = stage_mass_test::three_stage();
  const SweepResult s = solve_sweep(p);
  INFO(s.solution.brief_report());
  REQUIRE(s.solution.status == Status::kConverged);
  REQUIRE(s.levels.size() == 2);
  // Level 0: the stationary point wants λ_0 > 1; the constrained grid
  // maximum sits against the infeasible region.
  CHECK_FALSE(s.levels[0].stationary_feasible);
  CHECK(s.levels[0].stationary_lambda[0] > 1);
  CHECK(s.levels[0].best_feasible_on_edge);
  CHECK(s.levels[1].stages == std::vector<int>{1, 2});
  CHECK(s.levels[1].stationary_feasible);
  CHECK(s.solution.active_bounds == std::vector<int>{0});
  const LagrangeResult l = solve_lagrange(p);
  // The unconstrained stationary point is the Lagrange interior point.
  CHECK(max_difference(s.levels[0].stationary_lambda, l.interior.lambda) < 1e-9);
  CHECK(max_difference(s.solution.lambda, l.solution.lambda) < 1e-10);
  CHECK(s.solution.lambda_T == Approx(0.035020).margin(5e-7));
}

TEST_CASE("a single stage needs no sweep") {
  const StagingProblem p{{3000.0}, {0.1}, 4000.0, 100.0};
  const SweepResult s = solve_sweep(p);
  REQUIRE(s.solution.status == Status::kConverged);
  CHECK(s.solution.lambda[0] == Approx((std::exp(-4000.0 / 3000.0) - 0.1) / 0.9).epsilon(1e-13));
}

TEST_CASE("sweep options and problem checks give statuses with reasons") {
  SweepOptions o;
  o.points_per_dimension = 2;
  SweepResult s = solve_sweep(stage_mass_test::two_stage(1.5), o);
  CHECK(s.solution.status == Status::kInvalidInput);
  CHECK(s.solution.message == "sweep options: points_per_dimension must be at least 3");
  o = SweepOptions();
  o.max_stages = 2;
  s = solve_sweep(stage_mass_test::three_stage(), o);
  CHECK(s.solution.status == Status::kInvalidInput);
  CHECK(s.solution.message ==
        "the sweep handles at most 2 stages (its cost grows exponentially); use the Lagrange or NLP method");
  StagingProblem p = stage_mass_test::two_stage(1.5);
  p.structural_ratio[0] = 1.0;
  s = solve_sweep(p);
  CHECK(s.solution.status == Status::kInvalidInput);
  p = stage_mass_test::two_stage(1.5);
  p.delta_v_mps = 14100;
  s = solve_sweep(p);
  CHECK(s.solution.status == Status::kUnreachable);
  CHECK(s.solution.max_delta_v_mps == Approx(14033.9).margin(0.05));
}
