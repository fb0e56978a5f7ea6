#pragma once
// Bryson & Ho's maximum-radius orbit transfer in a given time (Applied
// Optimal Control, §2.5), non-dimensional: μ = r0 = m0 = 1. Constant thrust
// T, mass m(t) = m0 − ṁ t, thrust angle φ from the local horizontal.
//   x = (r, θ, u, v):  r' = u,  θ' = v/r,
//   u' = v²/r − μ/r² + T sinφ / m,  v' = −u v / r + T cosφ / m.
// Start r = 1, θ = 0, u = 0, v = 1; end u = 0, v = sqrt(μ/r); maximise r(t_f).

#include <cmath>

#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/ocp.h"

namespace libopt::orbit_raising {

struct Parameters {
  double mu = 1.0;
  double thrust = 0.1405;
  double mass_flow = 0.0749;
  double initial_mass = 1.0;
  double final_time = 3.32;
  double initial_radius = 1.0;
};

// The transfer phase: dynamics only (the cost is at the final event).
struct TransferPhase {
  Parameters data;
  int num_states() const { return 4; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& /*p*/,
                Vec<T>& dx) const {
    using std::cos;
    using std::sin;
    const T m = data.initial_mass - data.mass_flow * t;
    const T& r = x(0);
    dx(0) = x(2);
    dx(1) = x(3) / r;
    dx(2) = x(3) * x(3) / r - data.mu / (r * r) + data.thrust * sin(u(0)) / m;
    dx(3) = -x(2) * x(3) / r + data.thrust * cos(u(0)) / m;
  }
  // Closed form of the minimum principle for a thrust direction without
  // other control-dependent forces: thrust against (λ_u, λ_v).
  bool control_guess(double, const Eigen::VectorXd&, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd&, Eigen::VectorXd& u) const {
    u.resize(1);
    u(0) = std::atan2(-lambda(2), -lambda(3));
    return true;
  }
};

struct InitialState {
  Parameters data;
  int num_constraints() const { return 4; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - data.initial_radius;
    psi(1) = x(1);
    psi(2) = x(2);
    psi(3) = x(3) - std::sqrt(data.mu / data.initial_radius);
  }
};

struct CircularFinalOrbit {
  Parameters data;
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    using std::sqrt;
    psi(0) = x(2);
    psi(1) = x(3) - sqrt(data.mu / x(0));
  }
  template <class T>
  T cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return -x(0);  // maximise the final radius
  }
};

// Throws std::invalid_argument when a parameter is out of its domain.
void validate(const Parameters& p);

// The problem statement (one phase, fixed times).
OcpProblem make_problem(const Parameters& p = {});

// A cold-start guess of the states: a linear spiral from the initial
// circular orbit outwards to 1.5 times its radius (no costates).
StateGuess spiral_state_guess(const Parameters& p = {}, int nodes = 21);

}  // namespace libopt::orbit_raising
