#include "libopt/problems/vls/guess3d.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "libopt/problems/vls/guess.h"

namespace libopt::vls {

Guess initial_guess_3d(const Configuration& c, const OcpProblem& problem, double inclination_rad,
                       double target_radius_m, const Ascent3dOptions& options,
                       AzimuthBranch branch, int nodes) {
  check_inclination(c, inclination_rad);
  const int N = problem.num_phases();
  for (int k = 0; k < N; ++k)
    if (problem.num_states(k) != kStates3d)
      throw std::invalid_argument("initial_guess_3d: phase " + std::to_string(k) + " has " +
                                  std::to_string(problem.num_states(k)) +
                                  " states; pass the problem of make_problem_3d");
  if (nodes < 3) throw std::invalid_argument("initial_guess_3d: nodes_per_phase must be at least 3");
  // The planar profile to the 3-D target radius, on the problem's event times.
  Configuration planar_c = c;
  planar_c.mission.target_radius_m = target_radius_m;
  const std::vector<StateGuess> planar = initial_state_guess(planar_c, problem, nodes);

  const double lat = pad_latitude_rad(c);
  const double azimuth = inertial_launch_azimuth(inclination_rad, lat, branch);
  const double tf = problem.event_time(N).value;
  // The planar guess leaves the pad along the plane at the planar lift-off
  // speed; the pad really moves east (ω × r or the mission's speed).
  const Eigen::Vector3d dv0 =
      pad_velocity(c, options.pad_velocity) -
      planar_to_inertial(planar[0].x.col(0), lat, azimuth).segment<3>(3);

  Guess g;
  g.event_times.resize(N + 1);
  for (int e = 0; e <= N; ++e) g.event_times(e) = problem.event_time(e).value;
  g.phases.resize(N);
  for (int k = 0; k < N; ++k) {
    const StateGuess& p = planar[k];
    GuessPhase& out = g.phases[k];
    const int P = static_cast<int>(p.tau.size());
    out.tau = p.tau;
    out.x.resize(kStates3d, P);
    Eigen::VectorXd t(P);
    for (int j = 0; j < P; ++j) {
      t(j) = g.event_times(k) + p.tau(j) * (g.event_times(k + 1) - g.event_times(k));
      const double s = std::clamp(t(j) / tf, 0.0, 1.0);
      out.x.col(j) = planar_to_inertial(p.x.col(j), lat, azimuth);
      // The correction fades like the planar speed grows (s²), so that the
      // velocity gained, v − v_pad ≈ s² (v_c d₀ − v_pad), points along the
      // Δv the orbit needs: the guess's ground track leaves the pad at the
      // Earth-relative azimuth of that Δv.
      out.x.col(j).segment<3>(3) += (1.0 - s * s) * dv0;
    }
    const int m = problem.num_controls(k);
    out.u.resize(m, P);
    if (m == 0) continue;
    for (int j = 0; j < P; ++j) {
      // Acceleration by differences of the guess's velocity (one-sided at
      // the phase ends), less gravity: what thrust must provide.
      const int a = std::max(j - 1, 0), b = std::min(j + 1, P - 1);
      const double dt = t(b) - t(a);
      const Eigen::Vector3d r = out.x.col(j).head<3>();
      Eigen::Vector3d d = c.environment.mu / std::pow(r.norm(), 3) * r;  // −gravity
      if (dt > 0) d += (out.x.col(b).segment<3>(3) - out.x.col(a).segment<3>(3)) / dt;
      double up[3], east[3], north[3];
      internal::local_frame(r(0), r(1), r(2), up, east, north);
      const double du = d(0) * up[0] + d(1) * up[1] + d(2) * up[2];
      const double de = d(0) * east[0] + d(1) * east[1] + d(2) * east[2];
      const double dn = d(0) * north[0] + d(1) * north[1] + d(2) * north[2];
      const double h = std::hypot(de, dn);
      out.u(0, j) = std::atan2(du, h);
      // Thrust (nearly) vertical: no heading of its own; take the plane's.
      out.u(1, j) = h > 1e-6 * std::abs(du) ? std::atan2(de, dn) : azimuth;
    }
  }
  return g;
}

}  // namespace libopt::vls
