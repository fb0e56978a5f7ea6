// libopt::solve on a statement with a unit-norm control group: the orbit
// transfer with its thrust direction as a unit 2-vector (see
// tests/common/unit_vector_orbit.h), default options and no guess.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>

#include "libopt/problems/orbit_raising.h"
#include "libopt/solve.h"
#include "unit_vector_orbit.h"

using namespace libopt;

namespace {

constexpr double kReference = 1.5252777007;  // r(t_f), Bryson & Ho

double max_norm_error(const OcpTrajectory& tr) {
  double worst = 0.0;
  const PhaseTrajectory& p = tr.phases[0];
  for (Eigen::Index j = 0; j < p.u.cols(); ++j)
    worst = std::max(worst, std::abs(p.u.col(j).norm() - 1.0));
  return worst;
}

}  // namespace

TEST_CASE("solve: orbit transfer with a unit-vector thrust direction, default options, no guess",
          "[solve][unit_vector]") {
  const OcpProblem problem = testing::make_unit_vector_orbit();
  const SolveResult r = solve(problem);
  INFO(r.full_report());
  REQUIRE(r.status == Status::kConverged);
  REQUIRE(r.verified);
  CHECK(r.method == "collocation");
  CHECK(std::abs(-r.objective - kReference) < 1e-8);
  const PhaseTrajectory& p = r.trajectory.phases[0];
  CHECK(std::abs(p.x(0, p.x.cols() - 1) - kReference) < 1e-8);
  CHECK(max_norm_error(r.trajectory) < 1e-12);
  const VerificationCheck* unit = r.verification.find("unit_vectors");
  REQUIRE(unit != nullptr);
  CHECK(unit->passed);
  const VerificationCheck* lc = r.verification.find("legendre_clebsch");
  REQUIRE(lc != nullptr);
  CHECK(lc->value > 0.0);
  WARN("unit-vector orbit, kAuto: r_f = " << std::setprecision(12) << -r.objective << ", "
                                          << r.wall_time_s << " s; " << r.brief_report());
}

TEST_CASE("solve: orbit transfer with a unit-vector thrust direction, direct path only",
          "[solve][unit_vector]") {
  const OcpProblem problem = testing::make_unit_vector_orbit();
  SolveOptions options;
  options.method = SolveMethod::kDirect;
  // The default mesh target (1e-6) leaves r_f 2.0e-7 off on this and the
  // angle statement alike (Hermite–Simpson, mesh-limited): 1e-8 needs a
  // finer mesh.
  options.direct.mesh_tolerance = 1e-8;
  const SolveResult r = solve(problem, options);
  INFO(r.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK(r.method == "direct");
  CHECK(max_norm_error(r.trajectory) < 1e-8);
  WARN("unit-vector orbit, kDirect: r_f = " << std::setprecision(12) << -r.objective << " (error "
                                            << -r.objective - kReference << "), " << r.wall_time_s
                                            << " s");
  CHECK(std::abs(-r.objective - kReference) < 1e-8);
}

TEST_CASE("solve: the direct path gives the same NLP optimum for the unit-vector and angle statements",
          "[solve][unit_vector]") {
  // One fixed mesh: the NLPs are the same up to u = (sin phi, cos phi) at
  // every point (with refinement, the error estimates interpolate the
  // controls differently and the meshes part: 1.1e-9 apart).
  SolveOptions options;
  options.method = SolveMethod::kDirect;
  options.direct.mesh_refinement = false;
  const SolveResult v = solve(testing::make_unit_vector_orbit(), options);
  const SolveResult a = solve(orbit_raising::make_problem(), options);
  // The 21-node mesh's solutions re-simulate 1e-4 off: unverified, but
  // each NLP converged.
  REQUIRE(v.steps.front().method == "direct");
  REQUIRE(v.steps.front().status == Status::kConverged);
  REQUIRE(a.steps.front().status == Status::kConverged);
  WARN("kDirect: unit vector r_f = " << std::setprecision(12) << -v.objective << ", angle r_f = " << -a.objective
                                     << ", difference " << v.objective - a.objective);
  CHECK(std::abs(v.objective - a.objective) < 1e-10);
}
