// with_fitted_controls: a states-only guess gets the controls that fly it.
// On the double integrator x1' = x2, x2' = u with the optimal states
// x1 = 3t² − 2t³, x2 = 6t − 6t² the fitted control is u = x2' = 6 − 12t:
// exact at interior points (central differences of a quadratic), one-sided
// O(h) at the two ends.
#include <catch2/catch.hpp>

#include "double_integrator.h"
#include "libopt/solve.h"

using namespace libopt;

TEST_CASE("with_fitted_controls: the double integrator's states give u = 6 - 12t", "[solve][guess]") {
  const OcpProblem problem = testing::make_double_integrator(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  const int M = 41;
  Guess g;
  g.phases.resize(1);
  GuessPhase& p = g.phases[0];
  p.tau = Eigen::VectorXd::LinSpaced(M, 0.0, 1.0);
  p.x.resize(2, M);
  for (int j = 0; j < M; ++j) {
    const double t = p.tau(j);
    p.x(0, j) = 3 * t * t - 2 * t * t * t;
    p.x(1, j) = 6 * t - 6 * t * t;
  }
  const Guess fitted = with_fitted_controls(problem, g);
  const Eigen::MatrixXd& u = fitted.phases[0].u;
  REQUIRE(u.rows() == 1);
  REQUIRE(u.cols() == M);
  const double h = 1.0 / (M - 1);
  for (int j = 1; j + 1 < M; ++j) CHECK(u(0, j) == Approx(6.0 - 12.0 * p.tau(j)).margin(1e-6));
  // The ends: forward / backward differences, off by x2'' h / 2 = 6 h.
  CHECK(u(0, 0) == Approx(6.0 - 6.0 * h).margin(1e-6));
  CHECK(u(0, M - 1) == Approx(-6.0 + 6.0 * h).margin(1e-6));
  // States untouched; a guess that has controls keeps them.
  CHECK(fitted.phases[0].x == p.x);
  Guess given = g;
  given.phases[0].u = Eigen::MatrixXd::Constant(1, M, 0.25);
  CHECK(with_fitted_controls(problem, given).phases[0].u == given.phases[0].u);
  // And the direct path starts from them: converged, verified.
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  const SolveResult r = solve(problem, o, &g);
  INFO(r.full_report());
  REQUIRE(r.verified);
  CHECK(r.objective == Approx(6.0).epsilon(1e-6));
}
