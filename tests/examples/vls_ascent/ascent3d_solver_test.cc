// The 3-D ascent of vls_ascent (ascent3d_solver.h) against the planar
// model: the same optimum where the two models coincide, the measured and
// explained difference where they do not, and the direct and indirect
// paths agreeing. Every case passes libopt::verify's checks.
#include <cmath>
#include <iomanip>

#include <catch2/catch.hpp>

#include "ascent3d_solver.h"
#include "report3d.h"

using libopt::GuessPhase;
using libopt::PhaseTrajectory;
using libopt::Status;
namespace vls = libopt::vls;
using namespace vls_ascent;

namespace {

constexpr double kDeg = M_PI / 180.0;

double planar_final_mass(const AscentResult& r) {
  const auto& last = r.trajectory.phases.back();
  return last.x(4, last.x.cols() - 1);
}

void require_verified(const Ascent3dResult& r) {
  INFO(r.message << " [" << r.strategy << "]");
  REQUIRE(r.status == Status::kConverged);
  const Verification3d& v = r.verification;
  CHECK(v.passed);
  CHECK(v.boundary_residual_max <= 1e-8);
  CHECK(std::abs(v.resimulation.radius_m) <= 100.0);
  CHECK(std::abs(v.resimulation.speed_mps) <= 0.1);
  CHECK(std::abs(v.resimulation.radial_velocity_mps) <= 0.1);
  CHECK(v.last_stage_propellant_used_kg <= v.last_stage_propellant_kg);
  if (r.method == "collocation") {
    CHECK(v.hamiltonian_max_abs <= 1e-6);
    CHECK(v.min_hamiltonian_curvature > 0);
  }
}

Mission3d mission(const vls::Configuration& c, double inclination_deg, vls::PadVelocity pad) {
  Mission3d m;
  m.inclination_rad = inclination_deg * kDeg;
  m.target_radius_m = c.mission.target_radius_m;
  m.pad_velocity = pad;
  return m;
}

SolveOptions method(const std::string& name) {
  SolveOptions o;
  o.method = name;
  o.residual_tolerance = 1e-8;  // agreement to 1e-6 needs the indirect optimum well inside it
  return o;
}

}  // namespace

TEST_CASE("3-D from the equator to i = 0 at the planar pad speed equals the planar optimum") {
  // On the equator, in the equatorial plane, with the planar model's
  // lift-off speed (463.8318 m/s eastwards, kMissionTangential) the 3-D
  // dynamics are the planar ones mapped to Cartesian coordinates
  // (tests/problems/vls/ascent3d_test.cc): the optima must coincide.
  //
  // At i = 0 the inclination condition (r × v)_z − |r × v| = 0 is
  // degenerate (it is never negative, so its gradient vanishes on the
  // solution): from the cold start Ipopt needs minutes. The 3-D solve
  // starts instead from the planar optimum flown in the equatorial plane
  // (states and pitch mapped, heading due east) and re-optimises every 3-D
  // degree of freedom, out of the plane included.
  vls::Configuration c = vls::named_configuration("thesis");
  c.environment.latitude_deg = 0.0;
  SolveOptions planar;
  planar.residual_tolerance = 1e-8;
  const AscentResult p = solve_ascent(c, planar);
  REQUIRE(p.status == Status::kConverged);
  WarmStart3d mapped;
  mapped.guess.event_times = p.trajectory.event_times;
  for (const PhaseTrajectory& ph : p.trajectory.phases) {
    GuessPhase g;
    g.t = ph.t;
    g.x.resize(7, ph.t.size());
    g.u.resize(ph.u.rows() > 0 ? 2 : 0, ph.t.size());
    for (Eigen::Index j = 0; j < ph.t.size(); ++j) {
      g.x.col(j) = vls::planar_to_inertial(ph.x.col(j), 0.0, M_PI / 2);
      if (ph.u.rows() > 0) g.u.col(j) << ph.u(0, j), M_PI / 2;
    }
    mapped.guess.phases.push_back(g);
  }
  const Ascent3dResult r = solve_ascent_3d(c, mission(c, 0.0, vls::PadVelocity::kMissionTangential),
                                           method("direct+indirect"), &mapped);
  require_verified(r);
  CHECK(r.warm_started);
  const double m3 = final_mass_3d(r), mp = planar_final_mass(p);
  WARN(std::setprecision(12) << "equator, i = 0: 3-D m_f " << m3 << " kg, planar m_f " << mp << " kg");
  CHECK(std::abs(m3 - mp) / mp < 1e-6);
  // The thesis' own latitude (2.3 deg S) moves the planar model's air by
  // 0.08 % (ω r cos δ): the planar thesis optimum 2907.656603 kg is 1e-5 away.
  CHECK(std::abs(m3 - 2907.656603) / 2907.656603 < 1e-4);
  CHECK(r.verification.inclination_deg == Approx(0.0).margin(1e-6));
  CHECK(r.launch_azimuth_deg == Approx(90.0).margin(0.01));
}

TEST_CASE("3-D from Alcantara due east with the pad at omega x r: faster than the planar optimum, as its costates predict") {
  // The planar model (and the thesis) lift off at 463.8318 m/s; the pad
  // really moves with the Earth at ω R cos δ = 464.73 m/s, 0.90 m/s more.
  // At i = |δ| = 2.3 deg (due east) that extra initial speed is the only
  // difference between the models: the minimum time falls by
  // ∂t_f/∂v(0) · Δv(0) to first order, λ_v(0) the costate of the
  // velocity at lift-off (physical units: s per m/s).
  const vls::Configuration c = vls::named_configuration("thesis");
  const double i = std::abs(c.environment.latitude_deg);
  const Ascent3dResult earth =
      solve_ascent_3d(c, mission(c, i, vls::PadVelocity::kEarthRotation), method("direct+indirect"));
  const Ascent3dResult tangential =
      solve_ascent_3d(c, mission(c, i, vls::PadVelocity::kMissionTangential), method("direct+indirect"));
  require_verified(earth);
  require_verified(tangential);
  REQUIRE(earth.method == "collocation");
  REQUIRE(tangential.method == "collocation");
  // kMissionTangential reproduces the planar thesis optimum.
  CHECK(final_mass_3d(tangential) == Approx(2907.656603).margin(1e-4));
  const Eigen::VectorXd x0e = earth.trajectory.phases.front().x.col(0);
  const Eigen::VectorXd x0t = tangential.trajectory.phases.front().x.col(0);
  const Eigen::Vector3d dv0 = x0e.segment<3>(3) - x0t.segment<3>(3);
  CHECK(dv0.norm() == Approx(0.8952).margin(1e-3));  // ω R cos δ − 463.8318 m/s
  // Trapezoid of the two lift-off costates: second order in Δv(0).
  const Eigen::Vector3d lambda_v = 0.5 * (earth.trajectory.phases.front().lambda.col(0).segment<3>(3) +
                                          tangential.trajectory.phases.front().lambda.col(0).segment<3>(3));
  const double dtf = final_time_3d(earth) - final_time_3d(tangential);
  const double dmf = final_mass_3d(earth) - final_mass_3d(tangential);
  const double predicted = lambda_v.dot(dv0);
  WARN(std::setprecision(10) << "Alcantara due east: m_f " << final_mass_3d(earth) << " kg (pad at omega x r) vs "
                             << final_mass_3d(tangential) << " kg (planar pad speed): +" << dmf << " kg, t_f "
                             << dtf << " s; lambda_v(0) . dv(0) = " << predicted << " s");
  CHECK(dtf < 0.0);
  CHECK(dtf == Approx(predicted).epsilon(1e-3));  // measured: 2e-6
  // The last stage burns at 20 kg/s until orbit: the time saved is mass kept.
  CHECK(dmf == Approx(-20.0 * dtf).epsilon(1e-6));
  CHECK(dmf == Approx(0.0544).margin(0.002));
}

TEST_CASE("3-D to i = 3.8 deg: direct and indirect (through the handoff) agree within 1e-6") {
  const vls::Configuration c = vls::named_configuration("thesis");
  const Mission3d m = mission(c, 3.8, vls::PadVelocity::kEarthRotation);
  const Ascent3dResult direct = solve_ascent_3d(c, m, method("direct"));
  const Ascent3dResult indirect = solve_ascent_3d(c, m, method("direct+indirect"));
  require_verified(direct);
  require_verified(indirect);
  CHECK(direct.method == "direct");
  CHECK(indirect.method == "collocation");
  const double md = final_mass_3d(direct), mi = final_mass_3d(indirect);
  WARN(std::setprecision(12) << "i = 3.8 deg: direct m_f " << md << " kg, indirect m_f " << mi << " kg");
  CHECK(std::abs(md - mi) / mi < 1e-6);
  CHECK(std::abs(final_time_3d(direct) - final_time_3d(indirect)) / final_time_3d(indirect) < 1e-6);
  CHECK(indirect.verification.inclination_deg == Approx(3.8).margin(1e-6));
}

TEST_CASE("3-D warm start: a neighbour's solution as the guess gives the same optimum as the cold start") {
  // The sweep's continuation step (vls_sweep): the i = 2.3 deg solution
  // starts i = 3.8 deg. Both the warm and the cold solve must land on the
  // same optimum (one branch: the north-east one).
  const vls::Configuration c = vls::named_configuration("thesis");
  const SolveOptions o = method("direct+indirect");
  const Ascent3dResult first = solve_ascent_3d(c, mission(c, 2.3, vls::PadVelocity::kEarthRotation), o);
  require_verified(first);
  const Mission3d m = mission(c, 3.8, vls::PadVelocity::kEarthRotation);
  const Ascent3dResult warm = solve_ascent_3d(c, m, o, &first.solution);
  const Ascent3dResult cold = solve_ascent_3d(c, m, o);
  require_verified(warm);
  require_verified(cold);
  CHECK(warm.warm_started);
  CHECK(final_mass_3d(warm) == Approx(final_mass_3d(cold)).epsilon(1e-9));
  CHECK(warm.launch_azimuth_deg == Approx(cold.launch_azimuth_deg).margin(1e-4));
}

TEST_CASE("3-D to i = 30 deg by continuation in inclination reaches the cold start's optimum") {
  // A cold start at 30 deg takes a minute of Ipopt iterations (heading far
  // from its optimum); steps of 4 deg from due east take about a second
  // each, as in vls_sweep's spine. The cold direct and direct+collocation
  // solves both give m_f = 2899.8055 kg, launch azimuth 60.81 deg (the
  // north-east branch).
  const vls::Configuration c = vls::named_configuration("thesis");
  const SolveOptions o = method("direct+indirect");
  Ascent3dResult r = solve_ascent_3d(c, mission(c, 2.3, vls::PadVelocity::kEarthRotation), o);
  require_verified(r);
  for (int k = 1; k <= 7; ++k) {
    const double i = 2.3 + (30.0 - 2.3) * k / 7.0;
    const WarmStart3d warm = r.solution;
    r = solve_ascent_3d(c, mission(c, i, vls::PadVelocity::kEarthRotation), o, &warm);
    INFO("i = " << i << " deg");
    require_verified(r);
    CHECK(r.warm_started);
  }
  WARN(std::setprecision(10) << "i = 30 deg: m_f " << final_mass_3d(r) << " kg, t_f " << final_time_3d(r)
                             << " s, launch azimuth " << r.launch_azimuth_deg << " deg");
  CHECK(r.verification.inclination_deg == Approx(30.0).margin(1e-6));
  CHECK(final_mass_3d(r) == Approx(2899.8055).margin(2e-3));
  CHECK(r.launch_azimuth_deg == Approx(60.81).margin(0.01));
  // 7.9 kg below due east: the Earth's rotation helps less off the equator's plane.
  CHECK(final_mass_3d(r) < 2907.711 - 7.0);
}

TEST_CASE("3-D: an inclination below the pad's latitude is rejected") {
  const vls::Configuration c = vls::named_configuration("thesis");
  CHECK_THROWS_AS(solve_ascent_3d(c, mission(c, 1.0, vls::PadVelocity::kEarthRotation), method("direct")),
                  std::invalid_argument);
}
