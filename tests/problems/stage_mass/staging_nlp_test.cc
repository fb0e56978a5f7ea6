// The NLP statement: exact gradients, bounds, a feasible start.
#include "libopt/problems/stage_mass/staging_nlp.h"

#include <stdexcept>

#include <catch2/catch.hpp>

#include "cases.h"

using namespace libopt::stage_mass;

namespace {

void check_gradient(const StagingNlp& nlp, bool objective, const Eigen::VectorXd& x) {
  Eigen::VectorXd g(nlp.dimension());
  auto f = [&](const Eigen::VectorXd& y, Eigen::VectorXd* grad) {
    return objective ? nlp.objective(y, grad) : nlp.delta_v_constraint(y, grad);
  };
  f(x, &g);
  for (int i = 0; i < nlp.dimension(); ++i) {
    const double h = 1e-6 * x[i];
    Eigen::VectorXd up = x, down = x;
    up[i] += h;
    down[i] -= h;
    CHECK(g[i] == Approx((f(up, nullptr) - f(down, nullptr)) / (2 * h)).epsilon(1e-7));
  }
}

}  // namespace

TEST_CASE("objective and constraint gradients match central differences") {
  const Eigen::Vector3d x(0.8, 0.3, 0.15);
  for (StagingObjective form : {StagingObjective::kNegativeLogPayloadRatio, StagingObjective::kNegativePayloadRatio}) {
    const StagingNlp nlp(stage_mass_test::three_stage(), {}, form);
    REQUIRE(nlp.dimension() == 3);
    check_gradient(nlp, true, x);
    check_gradient(nlp, false, x);
  }
  const StagingNlp log_form(stage_mass_test::three_stage());
  CHECK(log_form.objective(x, nullptr) == Approx(-std::log(0.8 * 0.3 * 0.15)));
  const StagingNlp raw(stage_mass_test::three_stage(), {}, StagingObjective::kNegativePayloadRatio);
  CHECK(raw.objective(x, nullptr) == Approx(-0.8 * 0.3 * 0.15));
}

TEST_CASE("the start is feasible and inside the bounds") {
  const StagingNlp nlp(stage_mass_test::three_stage());
  const Eigen::VectorXd x0 = nlp.initial_guess();
  CHECK(nlp.delta_v_constraint(x0, nullptr) == Approx(0).margin(1e-14));
  CHECK((x0.array() > nlp.lower_bounds().array()).all());
  CHECK((x0.array() < nlp.upper_bounds().array()).all());
  CHECK(x0[0] == Approx(x0[2]));
}

TEST_CASE("the reduced NLP holds fixed stages at lambda = 1") {
  const StagingNlp nlp(stage_mass_test::three_stage(), {0});
  REQUIRE(nlp.dimension() == 2);
  CHECK(nlp.free_stages() == std::vector<int>{1, 2});
  CHECK(nlp.full_lambda(Eigen::Vector2d(0.3, 0.2)) == std::vector<double>{1.0, 0.3, 0.2});
  const StagingProblem reduced = reduced_problem(stage_mass_test::three_stage(), {0});
  CHECK(nlp.delta_v_constraint(Eigen::Vector2d(0.3, 0.2), nullptr) ==
        Approx((delta_v_mps(reduced, {0.3, 0.2}) - 9500) / 9500));
  check_gradient(nlp, false, Eigen::Vector2d(0.3, 0.2));
}

TEST_CASE("an invalid NLP statement throws with the reason") {
  StagingProblem p = stage_mass_test::two_stage(1.5);
  p.structural_ratio[0] = 1.5;
  CHECK_THROWS_WITH(StagingNlp(p), "stage 0: structural ratio 1.5 must be below 1 (at 1 the stage is all "
                                   "structure and gives no delta-v)");
  CHECK_THROWS_WITH(StagingNlp(stage_mass_test::two_stage(1.5), {0, 1}),
                    "every stage is held at lambda = 1: leave at least one stage free");
  CHECK_THROWS_AS(StagingNlp(stage_mass_test::two_stage(1.5), {2}), std::invalid_argument);
}
