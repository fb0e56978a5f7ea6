#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "orbit_guess.h"

using namespace libopt;

TEST_CASE("Bryson-Ho orbit transfer by collocation from a constant-costate guess") {
  const OcpProblem ocp = orbit_raising::make_problem();
  IndirectMpbvp bvp(ocp);
  const MpbvpSolution guess = testing::orbit_cold_guess(bvp);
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
