#pragma once
// The smallest phases tests state problems with: one state, one control,
// x' = u, without a running cost (H affine in u, switching function H_u = λ)
// or with L = ½ u² (regular, H_uu = 1).

#include "libopt/ocp.h"

namespace libopt::testing {

struct Integrator {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0);
  }
};

struct EnergyIntegrator : Integrator {
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};

}  // namespace libopt::testing
