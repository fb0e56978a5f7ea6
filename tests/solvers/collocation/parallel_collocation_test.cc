// CollocationOptions::threads changes where the points and intervals are
// evaluated, never a bit of the result: each is computed alone into its own
// place and every sum over them runs in a fixed order.
#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "orbit_guess.h"
#include "two_phase_jump.h"

using namespace libopt;

namespace {

// Every value of two solutions, compared exactly.
void require_identical(const CollocationResult& a, const CollocationResult& b) {
  REQUIRE(a.solution.phases.size() == b.solution.phases.size());
  for (size_t k = 0; k < a.solution.phases.size(); ++k) {
    REQUIRE(a.solution.phases[k].tau.size() == b.solution.phases[k].tau.size());
    CHECK((a.solution.phases[k].tau.array() == b.solution.phases[k].tau.array()).all());
    CHECK((a.solution.phases[k].y.array() == b.solution.phases[k].y.array()).all());
  }
  CHECK((a.solution.parameters.array() == b.solution.parameters.array()).all());
  CHECK(a.summary.status == b.summary.status);
  CHECK(a.summary.newton_iterations == b.summary.newton_iterations);
  CHECK(a.summary.mesh_points == b.summary.mesh_points);
  CHECK(a.summary.rhs_evaluations == b.summary.rhs_evaluations);
  CHECK(a.summary.max_residual == b.summary.max_residual);
  CHECK(a.summary.boundary_residual == b.summary.boundary_residual);
}

CollocationResult solve_with(const Mpbvp& bvp, const MpbvpSolution& guess, CollocationScheme scheme, int threads,
                             double tolerance) {
  CollocationOptions options;
  options.scheme = scheme;
  options.threads = threads;
  options.residual_tolerance = tolerance;
  return solve_collocation(bvp, guess, options);
}

}  // namespace

TEST_CASE("orbit transfer by collocation: the same solution bit for bit on 1, 2 and 3 threads") {
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto6);
  INFO("scheme " << static_cast<int>(scheme));
  IndirectMpbvp bvp(orbit_raising::make_problem());
  const MpbvpSolution guess = testing::orbit_cold_guess(bvp);
  const CollocationResult one = solve_with(bvp, guess, scheme, 1, 1e-8);
  INFO(one.summary.full_report());
  REQUIRE(one.summary.status == Status::kConverged);
  CHECK(one.summary.threads == 1);
  const auto& y = one.solution.phases[0].y;
  CHECK(y(0, y.cols() - 1) == Approx(1.52527770065).margin(1e-9));
  for (int threads : {2, 3}) {
    INFO(threads << " threads");
    const CollocationResult many = solve_with(bvp, guess, scheme, threads, 1e-8);
    CHECK(many.summary.threads == threads);
    require_identical(one, many);
  }
}

TEST_CASE("two phases, a jump and free parameters: the same solution on 1 and 2 threads") {
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto5);
  INFO("scheme " << static_cast<int>(scheme));
  IndirectMpbvp bvp(testing::make_two_phase_jump_problem());
  std::vector<PhaseGuess> g(2);
  for (int k = 0; k < 2; ++k) {
    g[k].tau = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
    g[k].x = Eigen::RowVectorXd::LinSpaced(5, k == 0 ? 0.0 : 1.0, k == 0 ? 1.0 : 1.75);
    g[k].lambda = Eigen::VectorXd::Constant(1, -0.3);
  }
  const MpbvpSolution guess = bvp.make_guess(g);
  const CollocationResult one = solve_with(bvp, guess, scheme, 1, 1e-7);
  REQUIRE(one.summary.status == Status::kConverged);
  const CollocationResult two = solve_with(bvp, guess, scheme, 2, 1e-7);
  require_identical(one, two);
}

TEST_CASE("a negative or absurd thread count is invalid input, not a crash") {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  CollocationOptions options;
  for (int threads : {-1, 100000}) {
    options.threads = threads;
    const CollocationResult r = solve_collocation(bvp, testing::orbit_cold_guess(bvp), options);
    CHECK(r.summary.status == Status::kInvalidInput);
    CHECK_THAT(r.summary.message, Catch::Contains("threads must lie in [0, 1024]"));
  }
}
