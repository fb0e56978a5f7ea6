#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/solvers/collocation.h"
#include "two_phase_jump.h"

using namespace libopt;

namespace {

MpbvpSolution crude_guess(const IndirectMpbvp& bvp) {
  std::vector<PhaseGuess> g(2);
  for (int k = 0; k < 2; ++k) {
    g[k].tau = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
    g[k].x = Eigen::RowVectorXd::LinSpaced(5, k == 0 ? 0.0 : 1.0, k == 0 ? 1.0 : 1.75);
    g[k].lambda = Eigen::VectorXd::Constant(1, -0.3);
  }
  return bvp.make_guess(g);
}

}  // namespace

TEST_CASE("two-phase problem with a state jump and a free interface time: analytic optimum") {
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto4,
                                            CollocationScheme::kLobatto5, CollocationScheme::kLobatto6);
  INFO("scheme " << static_cast<int>(scheme));
  const OcpProblem ocp = testing::make_two_phase_jump_problem();
  IndirectMpbvp bvp(ocp);
  REQUIRE(bvp.num_parameters() == 1 + 3);  // t1, ν at three events
  CollocationOptions options;
  options.scheme = scheme;
  const CollocationResult r = solve_collocation(bvp, crude_guess(bvp), options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(r.solution);
  REQUIRE(tr.ok);
  CHECK(tr.event_times(1) == Approx(1.0).epsilon(1e-10));
  const auto& p0 = tr.phases[0];
  const auto& p1 = tr.phases[1];
  CHECK(p0.x(0, p0.x.cols() - 1) == Approx(1.0).epsilon(1e-10));
  CHECK(p1.x(0, 0) == Approx(1.5).epsilon(1e-10));
  CHECK(p1.x(0, p1.x.cols() - 1) == Approx(1.75).epsilon(1e-10));
  CHECK(p0.lambda(0, 0) == Approx(-1.0).epsilon(1e-10));
  CHECK(p1.lambda(0, 0) == Approx(-1.0).epsilon(1e-10));
  CHECK(p0.u(0, 3) == Approx(1.0).epsilon(1e-10));
  CHECK(p1.u(0, 1) == Approx(0.5).epsilon(1e-10));
  // Generated Hamiltonian jump condition: H⁻ = −1/2, H⁺ = −1/8.
  CHECK(p0.H(p0.H.size() - 1) == Approx(-0.5).epsilon(1e-10));
  CHECK(p1.H(0) == Approx(-0.125).epsilon(1e-10));
}

TEST_CASE("generated MPBVP Jacobians of the two-phase problem match finite differences") {
  const OcpProblem ocp = testing::make_two_phase_jump_problem();
  IndirectMpbvp bvp(ocp);
  MpbvpSolution at = crude_guess(bvp);
  at.parameters << 0.8, 0.2, -0.4, 0.3;
  const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
  INFO(check.worst);
  CHECK(check.entries > 50);
  CHECK(check.max_error < 1e-7);
}
