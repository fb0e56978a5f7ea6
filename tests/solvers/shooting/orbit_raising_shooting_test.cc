// Multiple shooting on the Bryson & Ho orbit transfer (problems/orbit_raising):
// the published answer, agreement with collocation, and identical bits for
// any thread count.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/shooting.h"
#include "orbit_guess.h"

using namespace libopt;

namespace {

// The same constant-costate cold start as the collocation test.
MpbvpSolution constant_costate_guess(const IndirectMpbvp& bvp) { return testing::orbit_cold_guess(bvp); }

double final_radius(const MpbvpSolution& s) {
  const auto& y = s.phases[0].y;
  return y(0, y.cols() - 1);
}

}  // namespace

TEST_CASE("Bryson-Ho orbit transfer by multiple shooting from a constant-costate guess") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const IndirectMpbvp bvp(ocp);
  const MpbvpSolution guess = constant_costate_guess(bvp);

  ShootingOptions options;
  options.segments_per_phase = 16;
  const ShootingResult shot = solve_shooting(bvp, guess, options);
  INFO(shot.summary.full_report());
  REQUIRE(shot.summary.status == Status::kConverged);
  CHECK(final_radius(shot.solution) == Approx(1.5252777).epsilon(1e-6));
  CHECK(shot.summary.boundary_residual <= 1e-8);
  CHECK(shot.summary.matching_residual <= 1e-8);
  CHECK(shot.summary.segments == 16);
  CHECK(shot.summary.failed_segment == -1);
  // The fine mesh: 10 intervals per segment, shared junctions.
  REQUIRE(shot.solution.phases[0].tau.size() == 16 * 10 + 1);
  CHECK(shot.solution.check_shape(bvp).empty());

  SECTION("agrees with collocation") {
    CollocationOptions co;
    co.residual_tolerance = 1e-8;
    const CollocationResult col = solve_collocation(bvp, guess, co);
    INFO(col.summary.full_report());
    REQUIRE(col.summary.status == Status::kConverged);
    CHECK(final_radius(shot.solution) == Approx(final_radius(col.solution)).epsilon(1e-7));
    // The whole trajectory (states and costates) at τ = j/20, a node of both
    // meshes (collocation refines the 21-point start mesh by splitting; the
    // shooting mesh has 10 points per segment of 1/16).
    double worst = 0.0;
    int compared = 0;
    auto node = [](const MpbvpPhaseMesh& m, double tau) {
      for (Eigen::Index i = 0; i < m.tau.size(); ++i)
        if (std::abs(m.tau(i) - tau) < 1e-12) return i;
      return Eigen::Index{-1};
    };
    for (int j = 0; j <= 20; ++j) {
      const Eigen::Index a = node(shot.solution.phases[0], j / 20.0);
      const Eigen::Index b = node(col.solution.phases[0], j / 20.0);
      REQUIRE(a >= 0);
      REQUIRE(b >= 0);
      const Eigen::VectorXd d = shot.solution.phases[0].y.col(a) - col.solution.phases[0].y.col(b);
      worst = std::max(worst, d.cwiseAbs().maxCoeff());
      ++compared;
    }
    CHECK(compared == 21);
    INFO("max |shooting - collocation| at the common nodes: " << worst);
    CHECK(worst <= 1e-6);
    CHECK((shot.solution.parameters - col.solution.parameters).cwiseAbs().maxCoeff() <= 1e-6);
  }

  SECTION("the trajectory layer accepts the shooting solution") {
    const OcpTrajectory trajectory = bvp.trajectory(shot.solution);
    INFO(trajectory.error);
    CHECK(trajectory.ok);
    // Fixed final time, time-invariant dynamics but time-varying mass: H̃ is
    // not constant; only check it is finite everywhere.
    CHECK(trajectory.phases[0].H.allFinite());
  }
}

TEST_CASE("multiple shooting gives identical bits with 1 and with 3 threads") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const IndirectMpbvp bvp(ocp);
  const MpbvpSolution guess = constant_costate_guess(bvp);
  ShootingOptions options;
  options.segments_per_phase = 7;  // not a multiple of the thread count
  options.threads = 1;
  const ShootingResult one = solve_shooting(bvp, guess, options);
  options.threads = 3;
  const ShootingResult three = solve_shooting(bvp, guess, options);
  INFO(one.summary.full_report());
  INFO(three.summary.full_report());
  REQUIRE(one.summary.status == Status::kConverged);
  REQUIRE(three.summary.status == Status::kConverged);
  CHECK(one.summary.threads == 1);
  CHECK(three.summary.threads == 3);
  REQUIRE(one.solution.phases[0].tau.size() == three.solution.phases[0].tau.size());
  CHECK(one.solution.phases[0].tau == three.solution.phases[0].tau);
  CHECK(one.solution.phases[0].y == three.solution.phases[0].y);  // bit for bit
  CHECK(one.solution.parameters == three.solution.parameters);
  CHECK(one.summary.iterations == three.summary.iterations);
  CHECK(one.summary.rhs_evaluations == three.summary.rhs_evaluations);
  CHECK(one.summary.boundary_residual == three.summary.boundary_residual);
  CHECK(one.summary.matching_residual == three.summary.matching_residual);
}
