#pragma once
// Small problems with closed-form bang–bang and singular solutions for the
// multi-arc tests.
#include <Eigen/Core>

#include "libopt/event.h"
#include "libopt/ocp.h"
#include "libopt/phase.h"

namespace multi_arc_test {

using libopt::Vec;

// x'' = u, |u| ≤ 1 (minimum time: running cost 1).
struct DoubleIntegrator {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& f) const {
    f(0) = x(1);
    f(1) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return T(1.0);
  }
};

// Fuller's problem: x'' = u, |u| ≤ 1, minimise ∫ x₁² dt (singular arc of order 2).
struct Fuller {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& f) const {
    f(0) = x(1);
    f(1) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return x(0) * x(0);
  }
};

// x' = u, |u| ≤ 1, minimise ∫ x² dt: S = λ, Ṡ = −2x, S̈ = −2u (order 1, u_s = 0).
struct Regulator1D {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& f) const {
    f(0) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return x(0) * x(0);
  }
};

// The state at the start (x⁺) or at the end (x⁻) fixed to `value`.
struct FixedState {
  Eigen::VectorXd value;
  bool start = true;
  int num_constraints() const { return static_cast<int>(value.size()); }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < value.size(); ++i) psi(i) = (start ? xp(i) : xm(i)) - value(i);
  }
};

}  // namespace multi_arc_test
