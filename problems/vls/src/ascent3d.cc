#include "libopt/problems/vls/ascent3d.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace libopt::vls {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Frame {
  Eigen::Vector3d up, east, north;
};

Frame frame_at(const Eigen::Vector3d& r) {
  double up[3], east[3], north[3];
  internal::local_frame(r(0), r(1), r(2), up, east, north);
  Frame f;
  f.up = Eigen::Vector3d(up[0], up[1], up[2]);
  f.east = Eigen::Vector3d(east[0], east[1], east[2]);
  f.north = Eigen::Vector3d(north[0], north[1], north[2]);
  return f;
}

double wrap_two_pi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

}  // namespace

bool AscentPhase3d::control_guess(double, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                  const Eigen::VectorXd&, Eigen::VectorXd& u) const {
  if (!powered) return false;
  const Eigen::Vector3d lv = lambda.segment<3>(3);
  const double n = lv.norm();
  if (!(n > 0.0)) return false;
  const Eigen::Vector3d e = -lv / n;
  const Frame f = frame_at(x.head<3>());
  u.resize(2);
  u(0) = std::asin(std::clamp(e.dot(f.up), -1.0, 1.0));
  // At vertical thrust the heading is arbitrary; atan2(0, 0) = 0 (north).
  u(1) = std::atan2(e.dot(f.east), e.dot(f.north));
  return true;
}

double pad_latitude_rad(const Configuration& c) { return c.environment.latitude_deg * kDeg; }

Eigen::Vector3d pad_position(const Configuration& c) {
  const double d = pad_latitude_rad(c);
  return c.mission.initial_radius_m * Eigen::Vector3d(std::cos(d), 0.0, std::sin(d));
}

Eigen::Vector3d pad_velocity(const Configuration& c, PadVelocity pad) {
  const Eigen::Vector3d r = pad_position(c);
  if (pad == PadVelocity::kMissionTangential)
    return c.mission.initial_tangential_mps * frame_at(r).east;
  return c.environment.omega_e * Eigen::Vector3d(-r(1), r(0), 0.0);
}

Eigen::Matrix<double, kStates3d, 1> launch_state_3d(const Configuration& c, PadVelocity pad) {
  Eigen::Matrix<double, kStates3d, 1> x;
  x << pad_position(c), pad_velocity(c, pad), c.mission.liftoff_mass_kg;
  return x;
}

void check_inclination(const Configuration& c, double inclination_rad) {
  const double d = std::abs(pad_latitude_rad(c));
  // A tolerance of round-off, so that i = |δ| computed in degrees passes.
  const double tol = 1e-12;
  if (!std::isfinite(inclination_rad) || inclination_rad < d - tol ||
      inclination_rad > M_PI - d + tol)
    throw std::invalid_argument(
        "vls 3-D ascent: inclination " + std::to_string(inclination_rad / kDeg) +
        " deg cannot be reached from latitude " + std::to_string(c.environment.latitude_deg) +
        " deg without a plane change; choose an inclination in [" + std::to_string(d / kDeg) +
        ", " + std::to_string(180.0 - d / kDeg) + "] deg");
}

double inertial_launch_azimuth(double inclination_rad, double latitude_rad, AzimuthBranch branch) {
  const double s = std::clamp(std::cos(inclination_rad) / std::cos(latitude_rad), -1.0, 1.0);
  const double a = std::asin(s);
  return wrap_two_pi(branch == AzimuthBranch::kNorthward ? a : M_PI - a);
}

Eigen::Matrix<double, kStates3d, 1> planar_to_inertial(const Eigen::VectorXd& planar,
                                                       double latitude_rad, double azimuth_rad) {
  if (planar.size() != 5)
    throw std::invalid_argument("planar_to_inertial: a planar state has 5 entries (r, sigma, u, v, m), not " +
                                std::to_string(planar.size()));
  const Eigen::Vector3d u0(std::cos(latitude_rad), 0.0, std::sin(latitude_rad));
  const Frame f = frame_at(u0);
  const Eigen::Vector3d d0 = std::sin(azimuth_rad) * f.east + std::cos(azimuth_rad) * f.north;
  const double r = planar(0), cs = std::cos(planar(1)), sn = std::sin(planar(1));
  const Eigen::Vector3d er = cs * u0 + sn * d0, et = -sn * u0 + cs * d0;
  Eigen::Matrix<double, kStates3d, 1> x;
  x << r * er, planar(2) * er + planar(3) * et, planar(4);
  return x;
}

double orbit_inclination(const Eigen::VectorXd& x) {
  const Eigen::Vector3d h = Eigen::Vector3d(x.head<3>()).cross(Eigen::Vector3d(x.segment<3>(3)));
  return std::acos(std::clamp(h(2) / h.norm(), -1.0, 1.0));
}

double launch_azimuth(const Environment& env, const Eigen::MatrixXd& x,
                      double min_horizontal_speed_mps) {
  if (x.rows() != kStates3d)
    throw std::invalid_argument("launch_azimuth: states have " + std::to_string(x.rows()) +
                                " rows; a 3-D ascent state has 7");
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const Eigen::Vector3d r = x.col(j).head<3>(), v = x.col(j).segment<3>(3);
    const Eigen::Vector3d w = v - env.omega_e * Eigen::Vector3d(-r(1), r(0), 0.0);
    const Frame f = frame_at(r);
    const double e = w.dot(f.east), n = w.dot(f.north);
    if (std::hypot(e, n) >= min_horizontal_speed_mps) return wrap_two_pi(std::atan2(e, n));
  }
  throw std::invalid_argument("launch_azimuth: no point of the " + std::to_string(x.cols()) +
                              " given moves at " + std::to_string(min_horizontal_speed_mps) +
                              " m/s horizontally over the ground; pass more points or a lower speed");
}

double launch_azimuth(const Environment& env, const OcpTrajectory& trajectory,
                      double min_horizontal_speed_mps) {
  if (trajectory.phases.empty())
    throw std::invalid_argument("launch_azimuth: the trajectory has no phases");
  return launch_azimuth(env, trajectory.phases.front().x, min_horizontal_speed_mps);
}

OcpProblem make_problem_3d(const Configuration& c, const Ascent3dOptions& options,
                           double inclination_rad, double target_radius_m) {
  validate(c);
  check_inclination(c, inclination_rad);
  if (!std::isfinite(target_radius_m) || target_radius_m <= c.mission.initial_radius_m)
    throw std::invalid_argument("vls 3-D ascent: target radius " + std::to_string(target_radius_m) +
                                " m must exceed the pad radius " +
                                std::to_string(c.mission.initial_radius_m) + " m");
  const PhaseLayout layout = phase_layout(c);
  const bool min_time = c.mission.objective == Objective::kMinimumTime;
  const std::vector<double> burnout = burnout_masses(c);
  OcpProblem ocp;
  // The planar model's scales: 100 s, cost 100 s or 1000 kg, 1000 km,
  // 1 km/s, 10 t.
  ocp.set_time_scale(100.0);
  ocp.set_cost_scale(min_time ? 100.0 : 1000.0);
  Eigen::VectorXd state_scale(kStates3d);
  state_scale << 1e6, 1e6, 1e6, 1e3, 1e3, 1e3, 1e4;
  for (int k = 0; k < layout.num_phases(); ++k) {
    const int si = layout.stage_of_phase[k];
    AscentPhase3d phase;
    phase.env = c.environment;
    phase.minimum_time = min_time;
    PhaseOptions po;
    po.state_names = {"rx", "ry", "rz", "vx", "vy", "vz", "m"};
    po.state_scale = state_scale;
    if (si < 0) {
      phase.powered = false;
      po.name = "coast";
    } else {
      const Stage& s = c.stages[si];
      phase.thrust = s.thrust_n;
      phase.mass_flow = s.mass_flow_kgps;
      phase.aero_set = s.aero_set;
      phase.aero_scale = c.aero_scale;
      phase.max_dynamic_pressure = options.max_dynamic_pressure_pa;
      po.name = s.name;
      po.state_lower =
          Eigen::VectorXd::Constant(kStates3d, -std::numeric_limits<double>::infinity());
      po.state_lower(6) = burnout[si];  // the propellant it has
      po.control_names = {"pitch", "heading"};
      po.angle_controls = {true, true};
    }
    ocp.add_phase(make_phase(phase), po);
  }
  LaunchState3d launch;
  launch.x0 = launch_state_3d(c, options.pad_velocity);
  EventOptions eo;
  eo.name = "lift-off";
  eo.constraint_scale = state_scale;
  ocp.set_event(0, make_event(launch), EventTime::fixed(0.0), eo);
  double t = 0.0;
  for (int k = 0; k + 1 < layout.num_phases(); ++k) {
    const int si = layout.stage_of_phase[k];
    EventOptions ev;
    if (si < 0) {
      t += options.coast_guess_s;
      ev.name = "ignition of " + c.stages[layout.stage_of_phase[k + 1]].name;
      ev.constraint_scale = state_scale;
      ocp.set_event(k + 1, make_event(Ignition3d{}), EventTime::free_time(t, 0.0, 1e5), ev);
    } else {
      const Stage& s = c.stages[si];
      t += s.burn_time_s();
      ev.name = "burnout of " + s.name;
      ev.constraint_scale.resize(8);
      ev.constraint_scale << 1e6, 1e6, 1e6, 1e3, 1e3, 1e3, 1e4, 1e4;
      ocp.set_event(k + 1, make_event(Burnout3d{burnout[si], s.dropped_mass_kg}),
                    EventTime::free_time(t, 0.0, 1e5), ev);
    }
  }
  const Stage& last = c.stages.back();
  TargetOrbit3d target;
  target.radius = target_radius_m;
  target.mu = c.environment.mu;
  target.cos_inclination = std::cos(inclination_rad);
  target.maximise_mass = !min_time;
  EventOptions fe;
  fe.name = "orbit insertion";
  fe.constraint_scale = Eigen::Vector4d(1e6, 1e3, 1e3, 1e3);
  ocp.set_event(layout.num_phases(), make_event(target),
                EventTime::free_time(t + 0.9 * last.burn_time_s(), 0.0, 1e5), fe);
  return ocp;
}

}  // namespace libopt::vls
