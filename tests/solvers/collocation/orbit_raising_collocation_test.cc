#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "orbit_guess.h"

using namespace libopt;

// r(t_f) to 1e-9 of the converged answer 1.52527770065 (SciPy's solve_bvp
// at tol 1e-8 gives 1.5252777006545), whatever the formula: the accuracy
// of the answer, not a formula-dependent defect.
TEST_CASE("Bryson-Ho orbit transfer by collocation from a constant-costate guess") {
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto4,
                                            CollocationScheme::kLobatto5, CollocationScheme::kLobatto6);
  INFO("scheme " << static_cast<int>(scheme));
  const OcpProblem ocp = orbit_raising::make_problem();
  IndirectMpbvp bvp(ocp);
  const MpbvpSolution guess = testing::orbit_cold_guess(bvp);
  CollocationOptions options;
  options.residual_tolerance = 1e-8;
  options.scheme = scheme;
  const CollocationResult result = solve_collocation(bvp, guess, options);
  INFO(result.summary.full_report());
  REQUIRE(result.summary.status == Status::kConverged);
  const auto& y = result.solution.phases[0].y;
  const double r_final = y(0, y.cols() - 1);
  CHECK(r_final == Approx(1.52527770065).margin(1e-9));
  // The higher-order formulas need far fewer points (Simpson: 1069).
  if (scheme == CollocationScheme::kLobatto5) CHECK(result.summary.mesh_points < 400);
  if (scheme == CollocationScheme::kLobatto6) CHECK(result.summary.mesh_points < 260);
  CHECK(result.summary.boundary_residual <= 1e-8);
  // Newton over all passes: 9 / 8 / 6 / 6 with the damping predicted and
  // corrected from the contraction (newton.h); 11 / 10 / 11 (three to five
  // stages) when it was halved on failure and doubled per iteration.
  const int most = scheme == CollocationScheme::kHermiteSimpson ? 9 : scheme == CollocationScheme::kLobatto4 ? 8 : 6;
  CHECK(result.summary.newton_iterations <= most);
}

// From a 6-point guess the five-stage formula's first mesh has 5 intervals,
// and Newton's predicted damping stalls at steps of a few thousandths near a
// singular Jacobian (60 iterations, not converged, without the fallback):
// the solve goes on by halving and doubling (newton.cc, kStalledSteps) and
// reaches the same answer.
TEST_CASE("orbit transfer by five-stage collocation from a 6-point guess: the stalled damping recovers") {
  const OcpProblem ocp = orbit_raising::make_problem();
  IndirectMpbvp bvp(ocp);
  CollocationOptions options;
  options.residual_tolerance = 1e-8;
  options.scheme = CollocationScheme::kLobatto5;
  const CollocationResult result = solve_collocation(bvp, testing::orbit_cold_guess(bvp, {}, 6), options);
  INFO(result.summary.full_report());
  REQUIRE(result.summary.status == Status::kConverged);
  const auto& y = result.solution.phases[0].y;
  CHECK(y(0, y.cols() - 1) == Approx(1.52527770065).margin(1e-9));
  CHECK(result.summary.newton_iterations <= 22);
}
