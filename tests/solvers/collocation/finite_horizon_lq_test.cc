// Cross-check of the generic indirect layer against the Riccati solver:
// the finite-horizon LQ problem over a long horizon has λ(0) ≈ S x(0).
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/problems/lqr/finite_horizon.h"
#include "libopt/problems/lqr/rendezvous.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/riccati.h"

using namespace libopt;

namespace {

void check_against_care(lqr::Subsystem subsystem, lqr::Approach approach) {
  const lqr::OrbitParameters orbit;
  const lqr::LinearModel model = lqr::model(subsystem, orbit);
  const lqr::Weights w = lqr::variant_weights(subsystem, lqr::WeightFamily::kOriginal, 0, {});
  const Eigen::VectorXd x0 = lqr::InitialStates().of(approach);
  const CareResult care = solve_care(model.A, model.B, w.Q, w.R);
  REQUIRE(care.status == Status::kConverged);
  // Horizon: 30 time constants of the slowest closed-loop mode.
  const double slowest = care.closed_loop_eigenvalues.real().cwiseAbs().minCoeff();
  const double horizon = 30.0 / slowest;
  IndirectMpbvp bvp(lqr::make_finite_horizon_problem(model.A, model.B, w.Q, w.R, x0, horizon));
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(41, 0.0, 1.0);
  g.x.resize(x0.size(), g.tau.size());
  for (Eigen::Index j = 0; j < g.tau.size(); ++j) g.x.col(j) = x0 * std::exp(-10.0 * g.tau(j));
  const MpbvpSolution guess = bvp.make_guess({g});
  const DerivativeCheck d = check_mpbvp_derivatives(bvp, guess, 8);
  INFO(d.worst);
  CHECK(d.max_error < 1e-6);
  CollocationOptions options;
  options.residual_tolerance = 1e-9;
  options.scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto5);
  INFO("scheme " << static_cast<int>(options.scheme));
  const CollocationResult r = solve_collocation(bvp, guess, options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(r.solution);
  const Eigen::VectorXd lambda0 = tr.phases[0].lambda.col(0);
  const Eigen::VectorXd expected = care.S * x0;
  INFO("lambda(0) = " << lambda0.transpose() << ", S x0 = " << expected.transpose());
  CHECK((lambda0 - expected).norm() <= 1e-6 * expected.norm());
  // And the control is the LQR law u = −K x at the start.
  const Eigen::VectorXd u0 = tr.phases[0].u.col(0);
  CHECK((u0 + care.K * x0).norm() <= 1e-6 * (care.K * x0).norm());
}

}  // namespace

TEST_CASE("finite-horizon LQ through the generic layer agrees with the CARE gain (H-bar)") {
  check_against_care(lqr::Subsystem::kHbar, lqr::Approach::kHbar);
}

TEST_CASE("finite-horizon LQ through the generic layer agrees with the CARE gain (RV-bar, V-bar)") {
  check_against_care(lqr::Subsystem::kRvbar, lqr::Approach::kVbar);
}
