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

struct LqCase {
  IndirectMpbvp bvp;
  MpbvpSolution guess;
  CareResult care;
  Eigen::VectorXd x0;
};

LqCase lq_case(lqr::Subsystem subsystem, lqr::Approach approach) {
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
  return {std::move(bvp), guess, care, x0};
}

// λ(0) = S x(0) and u(0) = −K x(0), to 1e-6 relative.
void check_start(const LqCase& c, const MpbvpSolution& solution) {
  const OcpTrajectory tr = c.bvp.trajectory(solution);
  const Eigen::VectorXd lambda0 = tr.phases[0].lambda.col(0);
  const Eigen::VectorXd expected = c.care.S * c.x0;
  INFO("lambda(0) = " << lambda0.transpose() << ", S x0 = " << expected.transpose());
  CHECK((lambda0 - expected).norm() <= 1e-6 * expected.norm());
  // And the control is the LQR law u = −K x at the start.
  const Eigen::VectorXd u0 = tr.phases[0].u.col(0);
  CHECK((u0 + c.care.K * c.x0).norm() <= 1e-6 * (c.care.K * c.x0).norm());
}

void check_against_care(lqr::Subsystem subsystem, lqr::Approach approach, double three_stage_tolerance) {
  const LqCase c = lq_case(subsystem, approach);
  const DerivativeCheck d = check_mpbvp_derivatives(c.bvp, c.guess, 8);
  INFO(d.worst);
  CHECK(d.max_error < 1e-6);
  CollocationOptions options;
  options.scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto5, CollocationScheme::kLobatto6);
  options.residual_tolerance = options.scheme == CollocationScheme::kHermiteSimpson ? three_stage_tolerance : 1e-9;
  INFO("scheme " << static_cast<int>(options.scheme));
  const CollocationResult r = solve_collocation(c.bvp, c.guess, options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  check_start(c, r.solution);
}

}  // namespace

TEST_CASE("finite-horizon LQ through the generic layer agrees with the CARE gain (H-bar)") {
  check_against_care(lqr::Subsystem::kHbar, lqr::Approach::kHbar, 1e-9);
}

TEST_CASE("finite-horizon LQ through the generic layer agrees with the CARE gain (RV-bar, V-bar)") {
  // 1e-9 is below what the three-stage formula attains on this problem
  // in double precision (next test).
  check_against_care(lqr::Subsystem::kRvbar, lqr::Approach::kVbar, 3e-9);
}

// Where the tolerance lies below the rounding floor, refinement stops
// cutting: on this problem cutting the last interval over 1e-9 pass after
// pass doubled its defect each time and ran away to the mesh limit.
TEST_CASE("three-stage collocation below its rounding floor ends at its precision limit, the answer still right") {
  const LqCase c = lq_case(lqr::Subsystem::kRvbar, lqr::Approach::kVbar);
  CollocationOptions options;
  options.residual_tolerance = 1e-9;
  const CollocationResult r = solve_collocation(c.bvp, c.guess, options);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kPrecisionLimit);
  CHECK_THAT(r.summary.message, Catch::Contains("at its rounding floor") && Catch::Contains("loosen residual_tolerance"));
  // Measured (Release and ASan alike): 6285 points, residual 1.89e-9;
  // the runaway this guards against reached 16910 points.
  CHECK(r.summary.mesh_points == Approx(6285).margin(60));
  CHECK(r.summary.max_residual == Approx(1.89e-9).epsilon(0.01));
  check_start(c, r.solution);
}
