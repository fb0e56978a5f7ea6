// The 3-D VLS ascent (problems/vls ascent3d.h) solved from its cold-start
// guess by direct transcription, then handed off to collocation: the two
// methods agree, the due-east case reproduces the planar optimum, and an
// inclined orbit is reached along the branch asked for.

#include <cmath>
#include <iomanip>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"

using namespace libopt;
using namespace libopt::vls;

namespace {

struct Solved {
  double mf_direct = 0.0, mf_indirect = 0.0, tf_indirect = 0.0, inclination = 0.0;
  double azimuth = 0.0, max_abs_h = 0.0, min_huu = 0.0;
};

Solved solve_3d(const Configuration& c, const Ascent3dOptions& options, double inclination,
                AzimuthBranch branch) {
  const double R = c.mission.target_radius_m;
  const OcpProblem ocp = make_problem_3d(c, options, inclination, R);
  const std::vector<StateGuess> guess =
      initial_guess_3d(c, ocp, inclination, R, options, branch).state_guesses();
  const DirectResult direct = solve_direct(ocp, &guess, DirectOptions{});
  INFO(direct.summary.full_report());
  REQUIRE(direct.status == Status::kConverged);
  const IndirectMpbvp bvp(ocp);
  CollocationOptions co;
  co.residual_tolerance = 1e-8;
  co.newton.max_iterations = 40;
  const CollocationResult indirect = solve_collocation(bvp, to_indirect_guess(bvp, direct), co);
  INFO(indirect.summary.full_report());
  REQUIRE(indirect.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(indirect.solution);
  Solved s;
  const Eigen::MatrixXd& dx = direct.phases.back().x;
  s.mf_direct = dx(6, dx.cols() - 1);
  const Eigen::MatrixXd& x = tr.phases.back().x;
  s.mf_indirect = x(6, x.cols() - 1);
  s.tf_indirect = tr.event_times(tr.event_times.size() - 1);
  s.inclination = orbit_inclination(x.col(x.cols() - 1));
  s.azimuth = launch_azimuth(c.environment, tr);
  s.max_abs_h = tr.max_abs_hamiltonian;
  s.min_huu = tr.min_hamiltonian_curvature;
  WARN(std::setprecision(10) << "3-D VLS, i " << inclination * 180 / M_PI << " deg: direct m_f "
                             << s.mf_direct << " kg (" << direct.summary.brief_report()
                             << "); indirect m_f " << s.mf_indirect << " kg, t_f " << s.tf_indirect
                             << " s, max|H| " << s.max_abs_h << ", min H_uu " << s.min_huu
                             << ", launch azimuth " << s.azimuth * 180 / M_PI << " deg ("
                             << indirect.summary.brief_report() << ")");
  return s;
}

}  // namespace

TEST_CASE("3-D VLS due east from the planar lift-off speed reproduces the planar optimum") {
  // i = |δ|: the plane leaving the pad due east. With the planar model's
  // lift-off speed (463.8318 m/s) the 3-D optimum is the planar one; the
  // planar indirect optimum is m_f = 2907.656603 kg, t_f = 326.267170 s.
  const Configuration c = named_configuration("thesis");
  Ascent3dOptions options;
  options.pad_velocity = PadVelocity::kMissionTangential;
  const Solved s = solve_3d(c, options, std::abs(pad_latitude_rad(c)), AzimuthBranch::kNorthward);
  CHECK(s.mf_indirect == Approx(2907.656603).margin(1e-4));
  CHECK(s.tf_indirect == Approx(326.267170).margin(1e-5));
  CHECK(std::abs(s.mf_direct - s.mf_indirect) / s.mf_indirect < 1e-5);
  CHECK(s.azimuth * 180 / M_PI == Approx(89.956).margin(0.01));
  CHECK(s.max_abs_h < 1e-8);
  CHECK(s.min_huu > 0.0);
}

// Hidden ([.]: not in the CI run): from the cold start this inclined case is
// sensitive to round-off in the first Ipopt iterations — on one build it
// converges in 3 s, on another (same sources, other link flags) the mesh
// refinement runs to its limit in 46 s. The 3-D driver's tests cover
// inclined orbits through libopt::solve instead.
TEST_CASE("3-D VLS to a 25 deg orbit along the southward branch: direct and indirect agree", "[.][slow]") {
  const Configuration c = named_configuration("thesis");
  const double inc = 25.0 * M_PI / 180;
  const Solved s = solve_3d(c, Ascent3dOptions{}, inc, AzimuthBranch::kSouthward);
  CHECK(s.inclination == Approx(inc).margin(1e-9));
  CHECK(std::abs(s.mf_direct - s.mf_indirect) / s.mf_indirect < 1e-5);
  CHECK(s.mf_indirect == Approx(2902.1699).margin(1e-3));  // 5.5 kg below due east
  CHECK(s.azimuth * 180 / M_PI == Approx(114.351).margin(0.01));  // south of east
  CHECK(s.max_abs_h < 1e-8);
  CHECK(s.min_huu > 0.0);
}
