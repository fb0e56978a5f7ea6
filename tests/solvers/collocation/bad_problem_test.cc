// Bad problems and bad options give statuses and messages, not crashes.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/solvers/collocation.h"
#include "orbit_guess.h"
#include "scalar_phases.h"

using namespace libopt;

namespace {

// x' = u with a NaN appearing beyond x = 0.5 (e.g. sqrt of a negative).
struct BreaksDown {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::sqrt;
    dx(0) = u(0) * sqrt(0.5 - x(0));
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};


struct FixValues {
  std::vector<double> values;  // all imposed on the same state
  int num_constraints() const { return static_cast<int>(values.size()); }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    const Vec<T>& x = xp.size() ? xp : xm;
    for (size_t i = 0; i < values.size(); ++i) psi(i) = x(0) - values[i];
  }
};

template <class Phase>
OcpProblem problem(std::vector<double> final_values) {
  OcpProblem ocp;
  ocp.add_phase(make_phase(Phase{}));
  ocp.set_event(0, make_event(FixValues{{0.0}}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(FixValues{final_values}), EventTime::fixed(1.0));
  return ocp;
}

MpbvpSolution guess(const IndirectMpbvp& bvp, double x_end) {
  PhaseGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(6, 0.0, 1.0);
  g.x = x_end * g.tau.transpose();
  g.lambda = Eigen::VectorXd::Constant(1, -0.5);
  return bvp.make_guess({g});
}

}  // namespace

TEST_CASE("NaN from the dynamics gives nan_detected naming where") {
  IndirectMpbvp bvp(problem<BreaksDown>({1.0}));
  const CollocationResult r = solve_collocation(bvp, guess(bvp, 1.0));
  CHECK(r.summary.status == Status::kNanDetected);
  CHECK_THAT(r.summary.message, Catch::Contains("phase 0"));
  CHECK_THAT(r.summary.message, Catch::Contains("NaN"));
}

TEST_CASE("NaN from the dynamics names the same point on 1 and 2 threads") {
  // About half the points fail; the first of them in the mesh is named,
  // whichever thread met it first.
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto5);
  IndirectMpbvp bvp(problem<BreaksDown>({1.0}));
  CollocationOptions options;
  options.scheme = scheme;
  const CollocationResult one = solve_collocation(bvp, guess(bvp, 1.0), options);
  options.threads = 2;
  const CollocationResult two = solve_collocation(bvp, guess(bvp, 1.0), options);
  INFO(one.summary.message);
  CHECK(one.summary.status == Status::kNanDetected);
  CHECK(two.summary.status == one.summary.status);
  CHECK(two.summary.message == one.summary.message);
}

TEST_CASE("contradictory boundary conditions fail with a status, not a crash") {
  IndirectMpbvp bvp(problem<testing::EnergyIntegrator>({1.0, 2.0}));  // x(1) = 1 and x(1) = 2
  const CollocationResult r = solve_collocation(bvp, guess(bvp, 1.5));
  INFO(r.summary.message);
  CHECK(r.summary.status != Status::kConverged);
  CHECK((r.summary.status == Status::kSingularJacobian ||
         r.summary.status == Status::kLineSearchFailure ||
         r.summary.status == Status::kMaxIterations));
}

TEST_CASE("invalid collocation options and guesses give invalid_input with the reason") {
  IndirectMpbvp bvp(problem<testing::EnergyIntegrator>({1.0}));
  CollocationOptions options;
  options.residual_tolerance = 0.0;
  CollocationResult r = solve_collocation(bvp, guess(bvp, 1.0), options);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK_THAT(r.summary.message, Catch::Contains("residual_tolerance must lie in (0, 1)"));
  MpbvpSolution bad = guess(bvp, 1.0);
  bad.phases[0].y(0, 2) = NAN;
  r = solve_collocation(bvp, bad);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK_THAT(r.summary.message, Catch::Contains("NaN"));
  bad = guess(bvp, 1.0);
  bad.parameters.resize(7);
  r = solve_collocation(bvp, bad);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK_THAT(r.summary.message, Catch::Contains("parameters"));
}

TEST_CASE("a solution the first mesh already resolves converges within a small mesh limit") {
  IndirectMpbvp bvp(problem<testing::EnergyIntegrator>({1.0}));
  CollocationOptions options;
  options.residual_tolerance = 1e-12;
  options.max_mesh_points = 8;
  const CollocationResult r = solve_collocation(bvp, guess(bvp, 0.3), options);
  // The exact solution is linear, so the defect is zero at once: converged.
  CHECK(r.summary.status == Status::kConverged);
}

TEST_CASE("the mesh limit is reported with the residual reached") {
  // The orbit transfer needs hundreds of points for a 1e-8 defect.
  IndirectMpbvp bvp(orbit_raising::make_problem());
  CollocationOptions options;
  options.residual_tolerance = 1e-8;
  options.max_mesh_points = 40;
  const CollocationResult r = solve_collocation(bvp, testing::orbit_cold_guess(bvp), options);
  CHECK(r.summary.status == Status::kMeshLimit);
  CHECK_THAT(r.summary.message, Catch::Contains("more than max_mesh_points = 40"));
  CHECK(r.summary.max_residual > 1e-8);
}
