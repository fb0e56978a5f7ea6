#include <cmath>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"

using namespace libopt;
using namespace libopt::vls;

namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::VectorXd planar_state(double r, double sigma, double u, double v, double m) {
  Eigen::VectorXd x(5);
  x << r, sigma, u, v, m;
  return x;
}

Eigen::VectorXd state3d(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double m) {
  Eigen::VectorXd x(7);
  x << r, v, m;
  return x;
}

// Time derivative of planar_to_inertial(x5) along the planar dynamics f5,
// in the equatorial plane (δ = 0, A = 90°): position r e_r(σ), velocity
// u e_r + v e_t, with e_r' = σ' e_t, e_t' = −σ' e_r.
Eigen::VectorXd mapped_derivative(const Eigen::VectorXd& x5, const Eigen::VectorXd& f5) {
  const double s = x5(1), u = x5(2), v = x5(3);
  const Eigen::Vector3d er(std::cos(s), std::sin(s), 0.0), et(-std::sin(s), std::cos(s), 0.0);
  Eigen::VectorXd d(7);
  d.head<3>() = f5(0) * er + x5(0) * f5(1) * et;
  d.segment<3>(3) = (f5(2) - v * f5(1)) * er + (f5(3) + u * f5(1)) * et;
  d(6) = f5(4);
  return d;
}

Eigen::VectorXd evaluate(const PhaseModel& phase, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  PhaseEvaluation e;
  phase.evaluate(10.0, x, u, Eigen::VectorXd(), DerivativeOrder::kValue, PhaseVariables::kAll,
                 nullptr, &e);
  return e.f;
}

// A circular orbit of radius R, inclination i, node Ω, argument of latitude ν.
Eigen::VectorXd circular_orbit(double R, double mu, double i, double node, double nu) {
  const Eigen::Vector3d e1(std::cos(node), std::sin(node), 0.0);
  const Eigen::Vector3d e2(-std::sin(node) * std::cos(i), std::cos(node) * std::cos(i), std::sin(i));
  const double vc = std::sqrt(mu / R);
  return state3d(R * (std::cos(nu) * e1 + std::sin(nu) * e2),
                 vc * (-std::sin(nu) * e1 + std::cos(nu) * e2), 1234.0);
}

}  // namespace

TEST_CASE("3-D dynamics in the equatorial plane equal the planar model's, mapped to Cartesian") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    for (const double aero_scale : {1.0, 0.0}) {
      Configuration c = named_configuration(name);
      c.environment.latitude_deg = 0.0;  // the plane is the equator: ω × r = ω r ê
      c.aero_scale = aero_scale;
      const OcpProblem planar = make_problem(c);
      const OcpProblem spatial = make_problem_3d(c, Ascent3dOptions{}, 0.3, 7.071e6);
      REQUIRE(planar.num_phases() == spatial.num_phases());
      const double wr = c.environment.omega_e * c.mission.initial_radius_m;
      for (int k = 0; k < planar.num_phases(); ++k) {
        // Lift-off (relative speed 0, 1e-9 and 0.9 m/s), the wind nearly
        // along the axis (series branch), transonic with α ≈ 20°, above the
        // atmosphere, and flying downwards.
        for (const auto& x5 :
             {planar_state(6378145.0, 0.0, 0.0, wr, 5e4), planar_state(6378145.0, 0.0, 0.0, wr + 1e-9, 5e4),
              planar_state(6378145.0, 0.0, 0.0, wr - 0.9, 5e4), planar_state(6.3795e6, 1e-4, 400.0, wr + 0.3, 4.5e4),
              planar_state(6.39e6, 0.01, 350.0, 720.0, 4e4), planar_state(6.45e6, 0.05, 900.0, 2500.0, 1.5e4),
              planar_state(6.9e6, 0.2, 600.0, 6000.0, 5e3), planar_state(6.42e6, -0.3, -200.0, 1500.0, 2e4)}) {
          for (const double beta : {M_PI / 2, 1.5707, 1.1, 0.35, -0.2}) {
            Eigen::VectorXd u5 = Eigen::VectorXd::Constant(planar.num_controls(k), beta);
            Eigen::VectorXd u3(spatial.num_controls(k));
            if (u3.size()) u3 << beta, M_PI / 2;  // heading east: in the plane
            const Eigen::VectorXd want = mapped_derivative(x5, evaluate(planar.phase(k), x5, u5));
            const Eigen::VectorXd got = evaluate(spatial.phase(k), planar_to_inertial(x5, 0.0, M_PI / 2), u3);
            INFO(name << " aero " << aero_scale << " phase " << k << " x5 " << x5.transpose()
                      << " beta " << beta << "\n got  " << got.transpose() << "\n want "
                      << want.transpose());
            // Round-off: positions' rates against the speed, accelerations
            // against the largest specific force in play (g, T/m).
            CHECK((got.head<3>() - want.head<3>()).norm() <= 1e-12 * want.head<3>().norm());
            CHECK((got.segment<3>(3) - want.segment<3>(3)).norm() <=
                  1e-12 * (10.0 + want.segment<3>(3).norm()));
            CHECK(got(6) == want(6));
          }
        }
      }
    }
  }
}

TEST_CASE("at the pad the 3-D dynamics of the eastward plane equal the planar model's at its latitude") {
  // The planar model moves the air at r ω cos δ0 everywhere; the 3-D model
  // at latitude δ0 has exactly that at σ = 0, in the plane leaving east.
  const Configuration c = named_configuration("thesis");
  const double lat = pad_latitude_rad(c);
  const OcpProblem planar = make_problem(c);
  const OcpProblem spatial = make_problem_3d(c, Ascent3dOptions{}, std::abs(lat), 7.071e6);
  for (int k = 0; k < planar.num_phases(); ++k) {
    for (const auto& x5 : {planar_state(6378145.0, 0.0, 0.0, 463.8318, 50591.0),
                           planar_state(6.3790e6, 0.0, 120.0, 470.0, 4.8e4),
                           planar_state(6.40e6, 0.0, 600.0, 900.0, 3e4)}) {
      for (const double beta : {M_PI / 2, 1.2}) {
        const Eigen::VectorXd want = evaluate(planar.phase(k), x5, Eigen::VectorXd::Constant(1, beta));
        const Eigen::VectorXd x = planar_to_inertial(x5, lat, M_PI / 2);
        const Eigen::VectorXd got = evaluate(spatial.phase(k), x, Eigen::Vector2d(beta, M_PI / 2));
        // Project the Cartesian acceleration on the pad's (up, east) axes:
        // at σ = 0, u' − v²/r and v' + u v/r.
        const Eigen::Vector3d up = x.head<3>().normalized();
        const Eigen::Vector3d east(0.0, 1.0, 0.0);
        const double r = x5(0), u = x5(2), v = x5(3);
        INFO("phase " << k << " x5 " << x5.transpose() << " beta " << beta);
        CHECK(got.segment<3>(3).dot(up) == Approx(want(2) - v * v / r).epsilon(1e-12));
        CHECK(got.segment<3>(3).dot(east) == Approx(want(3) + u * v / r).epsilon(1e-12).margin(1e-12));
        CHECK(std::abs(got.segment<3>(3).dot(Eigen::Vector3d(-std::sin(lat), 0.0, std::cos(lat)))) < 1e-12);
      }
    }
  }
}

TEST_CASE("AD derivatives of every 3-D phase and event match finite differences") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    for (const AeroModel model : {AeroModel::kThesisFits, AeroModel::kPchipTables}) {
      Configuration c = named_configuration(name);
      c.environment.aero_model = model;
      Ascent3dOptions options;
      options.max_dynamic_pressure_pa = 45000.0;
      const OcpProblem ocp = make_problem_3d(c, options, 25.0 * kDeg, 7.071e6);
      PhaseWeights w;
      w.running_cost = 0.7;
      w.dynamics = (Eigen::VectorXd(7) << -2e-3, 1e-3, 5e-4, -0.9, 0.6, -1.3, 2e-4).finished();
      const double lat = pad_latitude_rad(c);
      for (int k = 0; k < ocp.num_phases(); ++k) {
        w.path_constraints = Eigen::VectorXd::Constant(ocp.phase(k).num_path_constraints(), 0.5);
        // Mid-atmosphere with wind at a large angle, transonic, high up out
        // of the equatorial plane, and the wind within 0.1° of the axis
        // (the series branch of the normal force).
        const Eigen::VectorXd x_near_axis =
            planar_to_inertial(planar_state(6.40e6, 0.01, 500.0, 900.0, 3e4), lat, 60 * kDeg);
        std::vector<std::pair<Eigen::VectorXd, Eigen::Vector2d>> points = {
            {planar_to_inertial(planar_state(6.39e6, 0.01, 350.0, 720.0, 4e4), lat, 70 * kDeg), {1.1, 1.3}},
            {planar_to_inertial(planar_state(6.45e6, 0.05, 900.0, 2500.0, 1.5e4), lat, 50 * kDeg), {0.6, 0.7}},
            {planar_to_inertial(planar_state(6.9e6, 0.2, 600.0, 6000.0, 5e3), lat, 120 * kDeg), {0.2, 2.2}},
        };
        {
          // Thrust along the relative wind, tilted by 0.1°.
          const Eigen::Vector3d r = x_near_axis.head<3>();
          const Eigen::Vector3d wv = x_near_axis.segment<3>(3) - c.environment.omega_e * Eigen::Vector3d(-r(1), r(0), 0.0);
          const Eigen::Vector3d up = r.normalized(), east = Eigen::Vector3d::UnitZ().cross(r).normalized(),
                                north = up.cross(east);
          const double pitch = std::asin(wv.normalized().dot(up)) + 0.1 * kDeg;
          const double heading = std::atan2(wv.dot(east), wv.dot(north));
          points.push_back({x_near_axis, {pitch, heading}});
        }
        for (const auto& [x, u2] : points) {
          const Eigen::VectorXd u = u2.head(ocp.num_controls(k));
          const DerivativeCheck check = check_phase_derivatives(ocp.phase(k), 50.0, x, u, Eigen::VectorXd(), w, 1e-7);
          INFO(name << " phase " << k << ": " << check.worst);
          CHECK(check.max_error < 2e-5);
          CHECK(check.entries > 100);
        }
      }
      const Eigen::VectorXd xm = circular_orbit(7.0e6, c.environment.mu, 0.5, 0.3, 1.0) + 
                                 (Eigen::VectorXd(7) << 1e4, -2e4, 3e3, 20.0, -10.0, 30.0, 2e4).finished();
      Eigen::VectorXd xp = xm;
      xp(6) -= 5e3;
      for (int e = 0; e <= ocp.num_phases(); ++e) {
        const Eigen::VectorXd a = e > 0 ? xm : Eigen::VectorXd();
        const Eigen::VectorXd b = e < ocp.num_phases() ? xp : Eigen::VectorXd();
        const Eigen::VectorXd nu = Eigen::VectorXd::LinSpaced(ocp.event(e).num_constraints(), -1, 1);
        const DerivativeCheck check = check_event_derivatives(ocp.event(e), 100.0, a, b, Eigen::VectorXd(), 1.0, nu);
        INFO(name << " event " << e << ": " << check.worst);
        CHECK(check.max_error < 1e-6);
      }
    }
  }
}

TEST_CASE("3-D dynamics stay finite and differentiable at lift-off, also with vertical thrust") {
  for (const PadVelocity pad : {PadVelocity::kEarthRotation, PadVelocity::kMissionTangential}) {
    Configuration c = named_configuration("thesis");
    Ascent3dOptions options;
    options.pad_velocity = pad;
    const OcpProblem ocp = make_problem_3d(c, options, 40.0 * kDeg, 7.071e6);
    const Eigen::VectorXd x0 = launch_state_3d(c, pad);
    const Eigen::Vector3d r = x0.head<3>();
    const double wr = (x0.segment<3>(3) - c.environment.omega_e * Eigen::Vector3d(-r(1), r(0), 0.0)).norm();
    CHECK(wr == Approx(pad == PadVelocity::kEarthRotation ? 0.0 : 0.89523).margin(1e-5));
    for (const double pitch : {M_PI / 2, 1.4}) {
      PhaseEvaluation e;
      PhaseWeights w;
      w.running_cost = 1.0;
      w.dynamics = Eigen::VectorXd::Constant(7, 0.3);
      ocp.phase(0).evaluate(0.0, x0, Eigen::Vector2d(pitch, 0.7), Eigen::VectorXd(),
                            DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &e);
      CHECK(e.finite);
      CHECK(e.f.segment<3>(3).dot(r.normalized()) > 0);  // thrust lifts off
    }
  }
}

TEST_CASE("the target constraints vanish on exact circular inclined orbits, and only there") {
  const Configuration c = named_configuration("thesis");
  const double mu = c.environment.mu, R = 7.071e6;
  for (const double inc_deg : {2.3, 25.0, 63.4, 90.0, 98.0, 177.7}) {
    const OcpProblem ocp = make_problem_3d(c, Ascent3dOptions{}, inc_deg * kDeg, R);
    const EventModel& target = ocp.event(ocp.num_phases());
    REQUIRE(target.num_constraints() == 4);
    for (const double node : {0.0, 1.0, -2.5}) {
      for (const double nu : {0.0, 0.4, 3.0}) {
        EventEvaluation e;
        target.evaluate(300.0, circular_orbit(R, mu, inc_deg * kDeg, node, nu), Eigen::VectorXd(),
                        Eigen::VectorXd(), DerivativeOrder::kValue, 1.0, nullptr, &e);
        INFO("i " << inc_deg << " node " << node << " nu " << nu << ": " << e.psi.transpose());
        CHECK(e.psi.cwiseAbs().maxCoeff() < 1e-8);  // m, m/s
        CHECK(e.phi == 0.0);  // thesis: minimum time, no end cost
      }
    }
    // The same orbit flown the other way round, a plane tilted by 1°, 1 km
    // higher, 1 m/s faster: violated.
    auto violation = [&](const Eigen::VectorXd& x) {
      EventEvaluation e;
      target.evaluate(300.0, x, Eigen::VectorXd(), Eigen::VectorXd(), DerivativeOrder::kValue, 1.0, nullptr, &e);
      return e.psi.cwiseAbs().maxCoeff();
    };
    Eigen::VectorXd back = circular_orbit(R, mu, inc_deg * kDeg, 0.3, 0.4);
    back.segment<3>(3) *= -1.0;
    // (At i = 90° the reversed orbit is the same plane: no violation.)
    if (std::abs(std::cos(inc_deg * kDeg)) > 0.01) CHECK(violation(back) > 1.0);
    CHECK(violation(circular_orbit(R, mu, (inc_deg + 1.0) * kDeg, 0.3, 0.4)) > 1.0);
    CHECK(violation(circular_orbit(R + 1e3, mu, inc_deg * kDeg, 0.3, 0.4)) > 100.0);
    Eigen::VectorXd fast = circular_orbit(R, mu, inc_deg * kDeg, 0.3, 0.4);
    fast.segment<3>(3) *= 1.0 + 1.0 / std::sqrt(mu / R);
    CHECK(violation(fast) == Approx(1.0).epsilon(1e-3));
  }
}

TEST_CASE("inclinations the pad cannot reach are rejected") {
  const Configuration c = named_configuration("thesis");  // pad at 2.3° S
  CHECK_THROWS_AS(make_problem_3d(c, Ascent3dOptions{}, 2.0 * kDeg, 7.071e6), std::invalid_argument);
  CHECK_THROWS_WITH(make_problem_3d(c, Ascent3dOptions{}, 0.0, 7.071e6),
                    Catch::Contains("choose an inclination in [2.300000, 177.700000] deg"));
  CHECK_THROWS_AS(make_problem_3d(c, Ascent3dOptions{}, 178.0 * kDeg, 7.071e6), std::invalid_argument);
  CHECK_THROWS_AS(make_problem_3d(c, Ascent3dOptions{}, std::nan(""), 7.071e6), std::invalid_argument);
  CHECK_THROWS_AS(initial_guess_3d(c, make_problem_3d(c, {}, 0.5, 7.071e6), 1.0 * kDeg, 7.071e6),
                  std::invalid_argument);
  CHECK_NOTHROW(make_problem_3d(c, Ascent3dOptions{}, 2.3 * kDeg, 7.071e6));
  CHECK_NOTHROW(make_problem_3d(c, Ascent3dOptions{}, 177.7 * kDeg, 7.071e6));
  CHECK_THROWS_WITH(make_problem_3d(c, Ascent3dOptions{}, 0.5, 6.0e6), Catch::Contains("must exceed the pad radius"));
}

TEST_CASE("launch azimuth branches: both planes through the pad have the inclination asked") {
  const double lat = -2.3 * kDeg;
  for (const double inc_deg : {2.3, 10.0, 25.0, 90.0, 98.0, 150.0}) {
    const double north = inertial_launch_azimuth(inc_deg * kDeg, lat, AzimuthBranch::kNorthward);
    const double south = inertial_launch_azimuth(inc_deg * kDeg, lat, AzimuthBranch::kSouthward);
    INFO("i " << inc_deg << ": A north " << north / kDeg << ", south " << south / kDeg);
    CHECK(std::sin(north) * std::cos(lat) == Approx(std::cos(inc_deg * kDeg)).margin(1e-12));
    CHECK(std::cos(north) >= -1e-9);
    CHECK(std::cos(south) <= 1e-9);
    for (const double a : {north, south}) {
      const Eigen::VectorXd x = planar_to_inertial(planar_state(7e6, 0.3, 10.0, 7500.0, 1e3), lat, a);
      CHECK(orbit_inclination(x) / kDeg == Approx(inc_deg).margin(1e-8));
    }
  }
  CHECK(inertial_launch_azimuth(25.0 * kDeg, lat, AzimuthBranch::kNorthward) / kDeg == Approx(65.0992).margin(1e-4));
  CHECK(inertial_launch_azimuth(90.0 * kDeg, lat, AzimuthBranch::kNorthward) == Approx(0.0).margin(1e-12));
  CHECK(inertial_launch_azimuth(90.0 * kDeg, lat, AzimuthBranch::kSouthward) / kDeg == Approx(180.0));
}

TEST_CASE("the cold-start 3-D guess meets lift-off and the target orbit, and leaves along the chosen branch") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    const Configuration c = named_configuration(name);
    const double R = 7.071e6;
    for (const double inc_deg : {2.3, 25.0, 98.0}) {
      for (const AzimuthBranch branch : {AzimuthBranch::kNorthward, AzimuthBranch::kSouthward}) {
        const double inc = inc_deg * kDeg;
        const OcpProblem ocp = make_problem_3d(c, Ascent3dOptions{}, inc, R);
        const Guess g = initial_guess_3d(c, ocp, inc, R, Ascent3dOptions{}, branch);
        INFO(name << " i " << inc_deg << " branch " << static_cast<int>(branch));
        CHECK(g.validate(ocp) == "");
        CHECK(g.has_controls());
        // Lift-off state exactly.
        EventEvaluation e0;
        ocp.event(0).evaluate(0.0, Eigen::VectorXd(), g.phases[0].x.col(0), Eigen::VectorXd(),
                              DerivativeOrder::kValue, 1.0, nullptr, &e0);
        CHECK(e0.psi.cwiseAbs().maxCoeff() < 1e-6);
        // Target orbit exactly.
        const GuessPhase& last = g.phases.back();
        EventEvaluation ef;
        ocp.event(ocp.num_phases()).evaluate(g.event_times(ocp.num_phases()), last.x.col(last.num_points() - 1),
                                             Eigen::VectorXd(), Eigen::VectorXd(), DerivativeOrder::kValue,
                                             1.0, nullptr, &ef);
        CHECK(ef.psi.cwiseAbs().maxCoeff() < 1e-6);
        // Near-vertical thrust at lift-off, pitched over at insertion.
        CHECK(g.phases[0].u(0, 0) > 80.0 * kDeg);
        CHECK(last.u(0, last.num_points() - 1) < 30.0 * kDeg);
        // The ground track leaves along the Earth-relative azimuth of the
        // Δv from the pad's velocity to the orbit's: sin A_rel ∝ v_c sin A − v_pad.
        // (To within 2°: at the first point past 10 m/s, 3 km up, the air
        // there moves 0.2 m/s faster east than at the pad.)
        const double A = inertial_launch_azimuth(inc, pad_latitude_rad(c), branch);
        const double vc = std::sqrt(c.environment.mu / R);
        const double vpad = pad_velocity(c, PadVelocity::kEarthRotation).norm();
        const double expected = std::atan2(vc * std::sin(A) - vpad, vc * std::cos(A));
        const double flown = launch_azimuth(c.environment, g.phases[0].x);
        CHECK(std::remainder(flown - expected, 2 * M_PI) / kDeg == Approx(0.0).margin(2.0));
      }
    }
  }
}

TEST_CASE("launch_azimuth reads the ground-track heading of the first points that move") {
  const Configuration c = named_configuration("thesis");
  const Eigen::VectorXd x0 = launch_state_3d(c, PadVelocity::kEarthRotation);
  const Eigen::Vector3d r = x0.head<3>();
  const Eigen::Vector3d up = r.normalized(), east(0.0, 1.0, 0.0), north = up.cross(east);
  Eigen::MatrixXd x(7, 3);
  x.col(0) = x0;  // at rest on the pad: no heading
  x.col(1) = x0;
  x.col(1).segment<3>(3) += 50.0 * up + 3.0 * east;  // rising, 3 m/s drift: below 10 m/s
  x.col(2) = x0;
  x.col(2).segment<3>(3) += 80.0 * up + 20.0 * (std::sin(0.4) * east + std::cos(0.4) * north);
  CHECK(launch_azimuth(c.environment, x) == Approx(0.4).epsilon(1e-12));
  CHECK(launch_azimuth(c.environment, x, 2.0) == Approx(M_PI / 2).epsilon(1e-12));
  CHECK_THROWS_WITH(launch_azimuth(c.environment, x.leftCols(2)), Catch::Contains("pass more points"));
}

TEST_CASE("the generated 3-D MPBVP (costates, two-angle control solve, jumps) matches finite differences") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    const Configuration c = named_configuration(name);
    const double inc = 25.0 * kDeg, R = 7.071e6;
    const OcpProblem ocp = make_problem_3d(c, Ascent3dOptions{}, inc, R);
    IndirectMpbvp bvp(ocp);
    std::vector<PhaseGuess> guesses;
    for (const StateGuess& s : initial_guess_3d(c, ocp, inc, R, Ascent3dOptions{}, AzimuthBranch::kNorthward, 7)
                                   .state_guesses()) {
      PhaseGuess g;
      g.tau = s.tau;
      g.x = s.x;
      // Primer vector (−λ_v) up and north-east of the pad's horizon.
      g.lambda = (Eigen::VectorXd(7) << -1e-3, -2e-3, 1e-3, -0.4, -0.8, -0.3, 0.01).finished();
      guesses.push_back(g);
    }
    MpbvpSolution at = bvp.make_guess(guesses);
    for (Eigen::Index i = 0; i < at.parameters.size(); ++i)
      if (at.parameters(i) == 0.0) at.parameters(i) = 0.1 * std::sin(1.0 + i);
    // A step of 3e-7: at 1e-6 the differences' truncation error (∝ h²,
    // measured 1.7e-6 at 1e-6, 1.6e-7 at 3e-7) already reaches the bound.
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at, 3, 3e-7);
    INFO(name << ": " << check.worst);
    CHECK(check.entries > 1000);
    CHECK(check.max_error < 1e-6);
  }
}
