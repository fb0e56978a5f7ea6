#pragma once
// A two-phase test problem with a state jump and a free interface time whose
// optimum is known in closed form.
//
//   phase 0 on [0, t1]:  x' = u,      L = u²/2
//   phase 1 on [t1, 2]:  x' = a u,    L = u²/2,   a = 0.5
//   x(0) = 0;  x(t1⁺) = x(t1⁻) + J, J = 0.5;  x(2) = 1.75;  φ(t1) = κ t1, κ = 0.375
//
// For a given t1 the optimal controls are constant with a common costate
// λ; cost(t1) = κ t1 + D²/(2(t1 + a²(2 − t1))), D = 1.75 − J, minimal at
// t1 = 1 with λ = −1, u = 1 then 0.5, x(t1⁻) = 1, x(t1⁺) = 1.5, cost 1.
// The Hamiltonian jumps: H⁻ − H⁺ + κ = 0 with H⁻ = −½, H⁺ = −⅛.

#include "libopt/ocp.h"

namespace libopt::testing {

struct ScaledControlPhase {
  double gain;
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = gain * u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};

struct FixState {
  double value;
  bool at_start;
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = (at_start ? xp(0) : xm(0)) - value;
  }
};

struct JumpWithTimeCost {
  double jump, kappa;
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = xp(0) - xm(0) - jump;
  }
  template <class T>
  T cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return kappa * t;
  }
};

inline OcpProblem make_two_phase_jump_problem(double t1_guess = 0.7) {
  OcpProblem ocp;
  PhaseOptions first, second;
  first.name = "first";
  second.name = "second";
  ocp.add_phase(make_phase(ScaledControlPhase{1.0}), first);
  ocp.add_phase(make_phase(ScaledControlPhase{0.5}), second);
  ocp.set_event(0, make_event(FixState{0.0, true}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(JumpWithTimeCost{0.5, 0.375}), EventTime::free_time(t1_guess, 0.0, 2.0),
                {"switch", {}});
  ocp.set_event(2, make_event(FixState{1.75, false}), EventTime::fixed(2.0));
  return ocp;
}

}  // namespace libopt::testing
