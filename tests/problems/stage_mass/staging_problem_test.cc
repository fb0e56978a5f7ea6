// Problem checks (exact statuses and messages), stage masses, reduction.
#include "libopt/problems/stage_mass/staging_problem.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cases.h"

using namespace libopt::stage_mass;
using libopt::Status;

namespace {

ProblemCheck check_with(void (*edit)(StagingProblem&)) {
  StagingProblem p = stage_mass_test::two_stage(1.5);
  edit(p);
  return check_staging_problem(p);
}

}  // namespace

TEST_CASE("a valid problem passes and reports its achievable maximum") {
  const ProblemCheck c = check_staging_problem(stage_mass_test::two_stage(1.5));
  CHECK(c.ok());
  CHECK(c.message.empty());
  const double ve1 = 1962.0;
  CHECK(c.max_delta_v_mps == Approx(-ve1 * std::log(0.07) - 1.5 * ve1 * std::log(0.05)));
  CHECK(max_delta_v_mps(stage_mass_test::two_stage(1.5)) == Approx(c.max_delta_v_mps));
}

TEST_CASE("degenerate problems give kInvalidInput with what to change") {
  ProblemCheck c = check_with([](StagingProblem& p) { p.structural_ratio[1] = 1.0; });
  CHECK(c.status == Status::kInvalidInput);
  CHECK(c.message ==
        "stage 1: structural ratio 1 must be below 1 (at 1 the stage is all structure and gives no delta-v)");
  c = check_with([](StagingProblem& p) { p.structural_ratio[0] = 1.2; });
  CHECK(c.message ==
        "stage 0: structural ratio 1.2 must be below 1 (at 1 the stage is all structure and gives no delta-v)");
  c = check_with([](StagingProblem& p) { p.structural_ratio[0] = 0.0; });
  CHECK(c.status == Status::kInvalidInput);
  CHECK(c.message ==
        "stage 0: structural ratio 0 must be above 0 (every stage has some structure; 0 would allow "
        "unbounded delta-v)");
  c = check_with([](StagingProblem& p) { p.structural_ratio[0] = -0.1; });
  CHECK(c.status == Status::kInvalidInput);
  c = check_with([](StagingProblem& p) {
    p.exhaust_velocity_mps.clear();
    p.structural_ratio.clear();
  });
  CHECK(c.status == Status::kInvalidInput);
  CHECK(c.message == "no stages: give at least one stage (an exhaust velocity and a structural ratio)");
  c = check_with([](StagingProblem& p) { p.delta_v_mps = 0; });
  CHECK(c.status == Status::kInvalidInput);
  CHECK(c.message == "required delta-v must be positive (got 0 m/s)");
  c = check_with([](StagingProblem& p) { p.delta_v_mps = -100; });
  CHECK(c.message == "required delta-v must be positive (got -100 m/s)");
  c = check_with([](StagingProblem& p) { p.delta_v_mps = std::numeric_limits<double>::infinity(); });
  CHECK(c.message == "required delta-v is inf; give a finite value in m/s");
  c = check_with([](StagingProblem& p) { p.structural_ratio[1] = std::numeric_limits<double>::quiet_NaN(); });
  CHECK(c.message == "stage 1: structural ratio is nan; give a finite value strictly between 0 and 1");
  c = check_with([](StagingProblem& p) { p.exhaust_velocity_mps[0] = -5; });
  CHECK(c.message == "stage 0: exhaust velocity must be positive (got -5 m/s)");
  c = check_with([](StagingProblem& p) { p.structural_ratio.push_back(0.1); });
  CHECK(c.message == "exhaust_velocity_mps has 2 entries but structural_ratio has 3: give one of each per stage");
  c = check_with([](StagingProblem& p) { p.payload_kg = 0; });
  CHECK(c.message == "payload mass must be positive and finite (got 0 kg)");
}

TEST_CASE("a delta-v beyond the stages' maximum is kUnreachable with the maximum") {
  StagingProblem p = stage_mass_test::two_stage(1.5);
  p.delta_v_mps = 15000;
  const ProblemCheck c = check_staging_problem(p);
  CHECK(c.status == Status::kUnreachable);
  CHECK(c.max_delta_v_mps == Approx(14033.9).margin(0.05));
  CHECK(c.message ==
        "required delta-v 15000.0 m/s is not reachable: these stages give at most 14033.9 m/s, "
        "and only with an infinitely heavy vehicle; lower the delta-v, add a stage, or use stages "
        "with lower structural ratio or higher exhaust velocity");
  p.delta_v_mps = c.max_delta_v_mps;  // the limit itself needs λ_T = 0
  CHECK(check_staging_problem(p).status == Status::kUnreachable);
}

TEST_CASE("stage masses follow from the payload ratios") {
  const StagingProblem p = stage_mass_test::two_stage(1.5);
  const StageMassBreakdown m = stage_masses(p, {0.2, 0.05});
  CHECK(m.initial_mass_kg[1] == Approx(5000 / 0.05));
  CHECK(m.initial_mass_kg[0] == Approx(5000 / 0.05 / 0.2));
  CHECK(m.liftoff_mass_kg == m.initial_mass_kg[0]);
  CHECK(m.structure_kg[1] / (m.structure_kg[1] + m.propellant_kg[1]) == Approx(0.05));
  CHECK(m.structure_kg[0] + m.propellant_kg[0] == Approx(m.initial_mass_kg[0] - m.initial_mass_kg[1]));
  const StageMassBreakdown none = stage_masses(stage_mass_test::three_stage(), {1.0, 0.3, 0.1});
  CHECK(none.structure_kg[0] == 0.0);
  CHECK(none.propellant_kg[0] == 0.0);
  CHECK_THROWS_WITH(stage_masses(p, {1.2, 0.05}), "stage 0: payload ratio 1.2 must lie in (0, 1]");
  CHECK_THROWS_WITH(stage_masses(p, {0.5}),
                    "lambda has 1 entries for 2 stages: give one payload ratio per stage");
}

TEST_CASE("reduced problems drop stages and expand back with lambda = 1") {
  const StagingProblem p = stage_mass_test::three_stage();
  const StagingProblem r = reduced_problem(p, {0});
  REQUIRE(r.stages() == 2);
  CHECK(r.exhaust_velocity_mps[0] == p.exhaust_velocity_mps[1]);
  CHECK(r.structural_ratio[1] == p.structural_ratio[2]);
  CHECK(expand_lambda({0.3, 0.2}, {0}, 3) == std::vector<double>{1.0, 0.3, 0.2});
  CHECK(free_stages(3, {1}) == std::vector<int>{0, 2});
  CHECK_THROWS_WITH(reduced_problem(p, {3}), "cannot remove stage 3 of a 3-stage problem");
  CHECK(delta_v_mps(p, {1.0, 0.3, 0.2}) == Approx(delta_v_mps(r, {0.3, 0.2})));
}
