// Bryson & Ho's orbit transfer by direct transcription: the known optimum
// after mesh refinement, costate estimates against the indirect solution,
// and the handoff to the collocation MPBVP solver.

#include <cmath>
#include <iomanip>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

CollocationResult indirect_reference(const IndirectMpbvp& bvp, const MpbvpSolution& guess) {
  CollocationOptions options;
  options.residual_tolerance = 1e-8;
  return solve_collocation(bvp, guess, options);
}

}  // namespace

TEST_CASE("orbit transfer by direct transcription: r(t_f) after refinement, costates, handoff") {
  const OcpProblem ocp = orbit_raising::make_problem();
  DirectOptions options;
  options.nodes = 21;
  options.mesh_tolerance = 1e-6;
  const DirectResult direct = solve_direct(ocp, nullptr, options);
  INFO(direct.summary.full_report());
  REQUIRE(direct.status == Status::kConverged);
  REQUIRE(direct.summary.status == Status::kConverged);
  CHECK(direct.summary.refinements >= 1);
  CHECK(direct.summary.mesh_converged);
  const Eigen::MatrixXd& x = direct.phases[0].x;
  const double r_final = x(0, x.cols() - 1);
  CHECK(r_final == Approx(1.5252777).epsilon(1e-6));
  CHECK(direct.summary.objective == Approx(-r_final).epsilon(1e-12));
  CHECK(direct.event_times(1) == Approx(3.32));
  WARN("direct: r_f = " << std::setprecision(10) << r_final << ", "
                        << direct.summary.brief_report());

  // Handoff: the direct solution starts collocation, which converges the
  // exact indirect solution.
  const IndirectMpbvp bvp(ocp);
  const MpbvpSolution guess = to_indirect_guess(bvp, direct);
  REQUIRE(guess.check_shape(bvp).empty());
  const CollocationResult indirect = indirect_reference(bvp, guess);
  INFO(indirect.summary.full_report());
  REQUIRE(indirect.summary.status == Status::kConverged);
  const auto& y = indirect.solution.phases[0].y;
  CHECK(y(0, y.cols() - 1) == Approx(1.5252777).epsilon(1e-6));
  CHECK(indirect.summary.boundary_residual <= 1e-8);
  WARN("handoff: " << indirect.summary.brief_report());

  // Costate estimates against the indirect costates (scaled = physical
  // here), at the direct points, relative to max |λ|.
  const OcpTrajectory traj = bvp.trajectory(indirect.solution);
  double lambda_max = 0.0, error = 0.0, error_end = 0.0;
  const DirectPhaseTrajectory& p = direct.phases[0];
  for (Eigen::Index i = 0; i < p.tau.size(); ++i) {
    const Eigen::VectorXd yi = indirect.solution.interpolate(0, p.tau(i));
    const Eigen::VectorXd li = bvp.scaled_phase(0).physical_costate(yi.tail(4));
    lambda_max = std::max(lambda_max, li.lpNorm<Eigen::Infinity>());
    error = std::max(error, (p.lambda.col(i) - li).lpNorm<Eigen::Infinity>());
  }
  const Eigen::VectorXd l_end = traj.phases[0].lambda.col(traj.phases[0].lambda.cols() - 1);
  error_end = (p.lambda.col(p.tau.size() - 1) - l_end).lpNorm<Eigen::Infinity>();
  // ν estimates against the indirect multipliers.
  double nu_error = 0.0;
  for (int e = 0; e < 2; ++e)
    nu_error = std::max(nu_error, (direct.nu[e] - traj.multipliers[e]).lpNorm<Eigen::Infinity>());
  WARN("costate estimate error: max " << error << " (max |lambda| " << lambda_max
                                      << "), at t_f " << error_end << "; nu error " << nu_error);
  // Hermite–Simpson multiplier estimates are second order: 1.9e-3 relative on
  // the 52-node refined mesh; the ends (from the event conditions) are exact.
  CHECK(error / lambda_max < 5e-3);
  CHECK(error_end < 1e-4);
  CHECK(nu_error < 1e-3);
}

TEST_CASE("orbit transfer by direct transcription without refinement is close on a coarse mesh") {
  const OcpProblem ocp = orbit_raising::make_problem();
  DirectOptions options;
  options.nodes = 11;
  options.mesh_refinement = false;
  const DirectResult direct = solve_direct(ocp, nullptr, options);
  INFO(direct.summary.full_report());
  REQUIRE(direct.status == Status::kConverged);
  CHECK(direct.summary.refinements == 0);
  const Eigen::MatrixXd& x = direct.phases[0].x;
  CHECK(x(0, x.cols() - 1) == Approx(1.5252777).epsilon(1e-3));
  CHECK(direct.phases[0].tau.size() == 21);

  // The trajectory form for the shared checks: the same points, no Hamiltonian.
  const OcpTrajectory tr = to_trajectory(direct);
  REQUIRE(tr.phases.size() == 1);
  CHECK(tr.phases[0].x == direct.phases[0].x);
  CHECK(tr.phases[0].u == direct.phases[0].u);
  CHECK(tr.phases[0].lambda == direct.phases[0].lambda);
  CHECK(tr.event_times == direct.event_times);
  CHECK(tr.phases[0].H.size() == 21);
  CHECK(std::isnan(tr.phases[0].H(0)));
  CHECK(std::isnan(tr.max_abs_hamiltonian));
}
