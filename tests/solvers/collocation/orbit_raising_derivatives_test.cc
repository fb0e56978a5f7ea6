#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"

using namespace libopt;

TEST_CASE("orbit transfer: AD derivatives of every generated function match finite differences") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const Eigen::Vector4d x(1.2, 0.3, 0.1, 0.9);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.4);
  PhaseWeights w;
  w.running_cost = 1.0;
  w.dynamics = Eigen::Vector4d(-0.7, 0.1, -0.5, -1.1);
  const DerivativeCheck phase = check_phase_derivatives(ocp.phase(0), 1.3, x, u, Eigen::VectorXd(), w);
  INFO(phase.worst);
  CHECK(phase.max_error < 1e-7);

  const DerivativeCheck final_event = check_event_derivatives(
      ocp.event(1), 3.32, x, Eigen::VectorXd(), Eigen::VectorXd(), 1.0, Eigen::Vector2d(0.3, -0.8));
  INFO(final_event.worst);
  CHECK(final_event.max_error < 1e-7);

  IndirectMpbvp bvp(ocp);
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(7, 0.0, 1.0);
  g.x.resize(4, 7);
  for (int j = 0; j < 7; ++j) g.x.col(j) << 1.0 + 0.4 * g.tau(j), 2.0 * g.tau(j), 0.1, 1.0;
  g.lambda = Eigen::Vector4d(-1.0, 0.2, -0.6, -1.3);
  MpbvpSolution at = bvp.make_guess({g});
  at.parameters.setConstant(0.2);
  const DerivativeCheck mpbvp = check_mpbvp_derivatives(bvp, at);
  INFO(mpbvp.worst);
  CHECK(mpbvp.entries > 400);
  CHECK(mpbvp.max_error < 1e-6);
}
