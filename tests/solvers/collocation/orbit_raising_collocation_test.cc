#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"

using namespace libopt;

TEST_CASE("Bryson-Ho orbit transfer by collocation from a constant-costate guess") {
  const OcpProblem ocp = orbit_raising::make_problem();
  IndirectMpbvp bvp(ocp);
  PhaseGuess g;
  const int M = 21;
  g.tau = Eigen::VectorXd::LinSpaced(M, 0.0, 1.0);
  g.x.resize(4, M);
  for (int j = 0; j < M; ++j) {
    const double s = g.tau(j);
    g.x.col(j) << 1.0 + 0.5 * s, 2.5 * s, 0.0, 1.0 - 0.18 * s;
  }
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  const MpbvpSolution guess = bvp.make_guess({g});
  CollocationOptions options;
  options.residual_tolerance = 1e-8;
  const CollocationResult result = solve_collocation(bvp, guess, options);
  INFO(result.summary.full_report());
  REQUIRE(result.summary.status == Status::kConverged);
  const auto& y = result.solution.phases[0].y;
  const double r_final = y(0, y.cols() - 1);
  CHECK(r_final == Approx(1.5252777).epsilon(1e-6));
  CHECK(result.summary.boundary_residual <= 1e-8);
}
