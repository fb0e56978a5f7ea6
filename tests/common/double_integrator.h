#pragma once
// A double integrator steered to a target state in unit time with least
// control energy, for the minimum-violation form (libopt/relaxation.h):
//
//   x1' = x2, x2' = u,  L = u²/2,  t ∈ [0, 1],  x(0) = 0,  x(1) = x_f.
//
// With both final conditions relaxed (scales s, objective weight w, cost
// scale 1) the problem is  min w ∫u²/2 + ½ eᵀ W e,  e = x(1) − x_f,
// W = diag(1/s²). The minimum principle gives u(t) = −(1/w) bᵀΦ(1−t)ᵀ W e,
// so x(1) = −(1/w) G W e with the reachability Gramian
// G = ∫ Φ(1−t) b bᵀ Φ(1−t)ᵀ dt = [[1/3, 1/2], [1/2, 1]]; hence
//   x(1) = (w I + G W)⁻¹ G W x_f.

#include <Eigen/Dense>

#include "libopt/ocp.h"

namespace libopt::testing {

struct DoubleIntegrator {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = x(1);
    dx(1) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};

struct StartAtRest {
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
    psi(1) = x(1);
  }
};

struct ReachState {
  Eigen::Vector2d target;
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - target(0);
    psi(1) = x(1) - target(1);
  }
};

inline OcpProblem make_double_integrator(const Eigen::Vector2d& target,
                                         const Eigen::Vector2d& final_scale) {
  OcpProblem ocp;
  PhaseOptions steer;
  steer.state_names = {"x1", "x2"};
  ocp.add_phase(make_phase(DoubleIntegrator{}), steer);
  ocp.set_event(0, make_event(StartAtRest{}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(ReachState{target}), EventTime::fixed(1.0), {"target", final_scale});
  return ocp;
}

// x(1) of the relaxed problem with both final conditions relaxed.
inline Eigen::Vector2d relaxed_final_state(const Eigen::Vector2d& target,
                                           const Eigen::Vector2d& final_scale, double w) {
  Eigen::Matrix2d G;
  G << 1.0 / 3.0, 0.5, 0.5, 1.0;
  const Eigen::Matrix2d W = final_scale.cwiseAbs2().cwiseInverse().asDiagonal();
  return (w * Eigen::Matrix2d::Identity() + G * W).lu().solve(G * W * target);
}

}  // namespace libopt::testing
