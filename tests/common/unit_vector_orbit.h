#pragma once
// Bryson & Ho's orbit transfer (libopt/problems/orbit_raising.h) restated
// with the thrust direction as a unit 2-vector instead of an angle:
// u = (u_r, u_t) = (sin φ, cos φ), declared as a unit-norm control group,
//   u' = v²/r − μ/r² + T u_r / m,  v' = −u v / r + T u_t / m.
// No closed-form control hook: the indirect path's start is −b/|b| with
// b = H_u = (T/m)(λ_u, λ_v), which is also the exact minimiser (H is affine
// in the direction). Same optimum as the angle form: r(t_f) = 1.5252777007.
#include "libopt/ocp.h"
#include "libopt/problems/orbit_raising.h"

namespace libopt::testing {

struct DirectionTransferPhase {
  orbit_raising::Parameters data;
  int num_states() const { return 4; }
  int num_controls() const { return 2; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& /*p*/,
                Vec<T>& dx) const {
    const T m = data.initial_mass - data.mass_flow * t;
    const T& r = x(0);
    dx(0) = x(2);
    dx(1) = x(3) / r;
    dx(2) = x(3) * x(3) / r - data.mu / (r * r) + data.thrust * u(0) / m;
    dx(3) = -x(2) * x(3) / r + data.thrust * u(1) / m;
  }
};

inline OcpProblem make_unit_vector_orbit(const orbit_raising::Parameters& p = {}) {
  orbit_raising::validate(p);
  OcpProblem ocp;
  PhaseOptions phase;
  phase.name = "transfer";
  phase.state_names = {"r", "theta", "u", "v"};
  phase.control_names = {"u_r", "u_t"};
  phase.unit_vector_controls = {{0, 1}};
  ocp.add_phase(make_phase(DirectionTransferPhase{p}), phase);
  ocp.set_event(0, make_event(orbit_raising::InitialState{p}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(orbit_raising::CircularFinalOrbit{p}), EventTime::fixed(p.final_time),
                {"final orbit", {}});
  return ocp;
}

}  // namespace libopt::testing
