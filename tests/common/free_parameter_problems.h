#pragma once
// Test statements with free static parameters (ParameterKind::kFree).
#include <utility>

#include "libopt/ocp.h"

namespace libopt::testing {

// x' = u + p, x(0) = 0, x(1) = 1, minimise ½∫₀¹ u² dt + ½ p².
// With u constant, J(p) = ½ (1 − p)² + ½ p²: p* = ½, u* = ½, J* = ¼.
struct DriftPhase {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>& p, Vec<T>& dx) const {
    dx(0) = u(0) + p(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};

struct DriftStart {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
  }
};

struct DriftEnd {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - 1.0;
  }
  template <class T>
  T cost(const T&, const Vec<T>&, const Vec<T>&, const Vec<T>& p) const {
    return 0.5 * p(0) * p(0);
  }
};

// `p`: free (the test's subject) or fixed (J(p) at that value).
inline OcpProblem make_drift_problem(ParameterSpec p = ParameterSpec::free("p", 0.0, -10.0, 10.0, 0.5)) {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "drift";
  ocp.add_phase(make_phase(DriftPhase{}), o);
  ocp.set_event(0, make_event(DriftStart{}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(DriftEnd{}), EventTime::fixed(1.0), {"end", {}});
  ocp.add_parameter(std::move(p));
  return ocp;
}

}  // namespace libopt::testing
