// The segment Jacobian blocks from CVODES forward sensitivities against
// central finite differences of re-integrations (integrate_segment).
#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/shooting.h"
#include "toy_problems.h"

using namespace libopt;

namespace {

struct FdCheck {
  double worst_start = 0.0;       // max |S − FD| / (1 + |FD|) for ∂y_end/∂y_begin
  double worst_parameters = 0.0;  // same for ∂y_end/∂P
};

FdCheck check_segment(const Mpbvp& problem, int phase, double a, double b,
                      const Eigen::VectorXd& y0, const Eigen::VectorXd& P,
                      const ShootingOptions& options) {
  const SegmentIntegration base = integrate_segment(problem, phase, a, b, y0, P, options, true);
  INFO(base.message);
  REQUIRE(base.status == Status::kConverged);
  REQUIRE(base.d_start.rows() == y0.size());
  REQUIRE(base.d_start.cols() == y0.size());
  REQUIRE(base.d_parameters.cols() == P.size());
  FdCheck c;
  auto end_state = [&](const Eigen::VectorXd& y, const Eigen::VectorXd& p) {
    const SegmentIntegration s = integrate_segment(problem, phase, a, b, y, p, options, false);
    REQUIRE(s.status == Status::kConverged);
    return s.y_end;
  };
  for (Eigen::Index i = 0; i < y0.size(); ++i) {
    const double h = 1e-5 * (1.0 + std::abs(y0(i)));
    Eigen::VectorXd yp = y0, ym = y0;
    yp(i) += h;
    ym(i) -= h;
    const Eigen::VectorXd fd = (end_state(yp, P) - end_state(ym, P)) / (2.0 * h);
    const Eigen::ArrayXd err =
        (base.d_start.col(i) - fd).array().abs() / (1.0 + fd.array().abs());
    c.worst_start = std::max(c.worst_start, err.maxCoeff());
  }
  for (Eigen::Index i = 0; i < P.size(); ++i) {
    const double h = 1e-5 * (1.0 + std::abs(P(i)));
    Eigen::VectorXd pp = P, pm = P;
    pp(i) += h;
    pm(i) -= h;
    const Eigen::VectorXd fd = (end_state(y0, pp) - end_state(y0, pm)) / (2.0 * h);
    const Eigen::ArrayXd err =
        (base.d_parameters.col(i) - fd).array().abs() / (1.0 + fd.array().abs());
    c.worst_parameters = std::max(c.worst_parameters, err.maxCoeff());
  }
  return c;
}

}  // namespace

TEST_CASE("segment sensitivities of the orbit transfer MPBVP match finite differences") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const IndirectMpbvp bvp(ocp);
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(2, 0.0, 1.0);
  g.x.resize(4, 2);
  g.x << 1.0, 1.5, 0.0, 2.5, 0.0, 0.0, 1.0, 0.82;
  g.lambda = Eigen::Vector4d(-1.0, 0.3, -0.8, -1.1);
  const MpbvpSolution guess = bvp.make_guess({g});
  ShootingOptions options;
  for (bool error_control : {false, true}) {
    options.sensitivity_error_control = error_control;
    const double a = 0.25, b = 0.5;
    const FdCheck c = check_segment(bvp, 0, a, b, guess.interpolate(0, a), guess.parameters,
                                    options);
    INFO("sensitivity error control " << error_control);
    CHECK(c.worst_start <= 1e-6);
    CHECK(c.worst_parameters <= 1e-6);  // ν does not enter the dynamics: both zero
  }
}

TEST_CASE("segment sensitivities with respect to a parameter match finite differences") {
  const shooting_test::Pendulum problem;
  Eigen::VectorXd y0(2), P(1);
  y0 << 1.0, -0.3;
  P << 2.5;
  ShootingOptions options;
  const FdCheck c = check_segment(problem, 0, 0.1, 0.9, y0, P, options);
  CHECK(c.worst_start <= 1e-6);
  CHECK(c.worst_parameters <= 1e-6);

  options.integrator = ShootingIntegrator::kBdf;
  const FdCheck bdf = check_segment(problem, 0, 0.1, 0.9, y0, P, options);
  CHECK(bdf.worst_start <= 1e-6);
  CHECK(bdf.worst_parameters <= 1e-6);
}

TEST_CASE("integrate_segment rejects inputs that do not fit the problem") {
  const shooting_test::Pendulum problem;
  Eigen::VectorXd y0(3), P(1);
  y0.setZero();
  P << 1.0;
  const SegmentIntegration s = integrate_segment(problem, 0, 0.0, 1.0, y0, P, {});
  CHECK(s.status == Status::kInvalidInput);
  ShootingOptions bad;
  bad.max_steps = 0;
  const SegmentIntegration t = integrate_segment(problem, 0, 0.0, 1.0, Eigen::VectorXd::Zero(2),
                                                 P, bad);
  CHECK(t.status == Status::kInvalidInput);
  CHECK(t.message == "invalid options: max_steps must be at least 1");
}
