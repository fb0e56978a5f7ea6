#pragma once
// Textbook optimal-control problems with closed-form (or independently
// computed) answers, written only as statements, for the one-call solve.
#include <cmath>

#include <Eigen/Dense>

#include "libopt/ocp.h"

namespace libopt::testing {

// ---------------------------------------------------------------------------
// Brachistochrone: a bead from (0, 0) to (x_f, y_f) under gravity g in least
// time. x' = v sin θ, y' = −v cos θ, v' = g cos θ (θ from the downward
// vertical), v(0) = 0, free final time. The optimum is the cycloid
// x = R(φ − sin φ), y = −R(1 − cos φ) with t_f = φ_f sqrt(R/g).
struct BrachistochronePhase {
  double g = 9.81;
  int num_states() const { return 3; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::cos;
    using std::sin;
    dx(0) = x(2) * sin(u(0));
    dx(1) = -x(2) * cos(u(0));
    dx(2) = g * cos(u(0));
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return 0.0 * t + 1.0;
  }
};

struct FixedStart {
  Eigen::VectorXd x0;
  int num_constraints() const { return static_cast<int>(x0.size()); }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < x0.size(); ++i) psi(i) = x(i) - x0(i);
  }
};

// The first `target.size()` states reach `target`.
struct ReachPosition {
  Eigen::VectorXd target;
  int num_constraints() const { return static_cast<int>(target.size()); }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < target.size(); ++i) psi(i) = x(i) - target(i);
  }
};

inline OcpProblem make_brachistochrone(double xf = 10.0, double yf = -5.0, double g = 9.81) {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "descent";
  o.state_names = {"x", "y", "v"};
  o.control_names = {"theta"};
  o.angle_controls = {true};
  ocp.add_phase(make_phase(BrachistochronePhase{g}), o);
  ocp.set_event(0, make_event(FixedStart{Eigen::Vector3d(0, 0, 0)}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(ReachPosition{Eigen::Vector2d(xf, yf)}), EventTime::free_time(2.0, 0.1, 20.0));
  return ocp;
}

// t_f of the cycloid through (x_f, y_f): φ_f solves (φ − sin φ)/(1 − cos φ) = x_f/|y_f|.
inline double brachistochrone_time(double xf = 10.0, double yf = -5.0, double g = 9.81) {
  const double ratio = xf / -yf;
  double a = 1e-6, b = 2 * M_PI - 1e-6;
  auto f = [&](double p) { return (p - std::sin(p)) / (1 - std::cos(p)) - ratio; };
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (f(a) * f(m) <= 0 ? b : a) = m;
  }
  const double phi = 0.5 * (a + b), R = -yf / (1 - std::cos(phi));
  return phi * std::sqrt(R / g);
}

// ---------------------------------------------------------------------------
// Zermelo's problem (Bryson & Ho §2.7): a ship of speed V steers to the
// origin in least time through a current u = −V y / h along x.
// x' = V cos θ − V y/h, y' = V sin θ. The minimum principle gives
// tan θ linear in time, dθ/dt = (V/h) cos²θ, and V sec θ + u(y) constant,
// hence (with y_f = 0)
//   y = h (sec θ − sec θ_f),
//   x = h [½ ln|(sec θ + tan θ)/(sec θ_f + tan θ_f)| − ½ (sec θ tan θ − sec θ_f tan θ_f)
//          + sec θ_f (tan θ − tan θ_f)],
//   t_f = (h/V)(tan θ_f − tan θ_0).
struct ZermeloPhase {
  double V = 1.0, h = 1.0;
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::cos;
    using std::sin;
    dx(0) = V * cos(u(0)) - V * x(1) / h;
    dx(1) = V * sin(u(0));
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return 0.0 * t + 1.0;
  }
};

inline OcpProblem make_zermelo(double x0 = 3.66, double y0 = -1.86) {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "crossing";
  o.state_names = {"x", "y"};
  o.control_names = {"theta"};
  o.angle_controls = {true};
  ocp.add_phase(make_phase(ZermeloPhase{}), o);
  ocp.set_event(0, make_event(FixedStart{Eigen::Vector2d(x0, y0)}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(ReachPosition{Eigen::Vector2d(0, 0)}), EventTime::free_time(5.0, 0.1, 50.0));
  return ocp;
}

// t_f of the closed form: Newton on (θ_0, θ_f) from a start in the right branch.
inline double zermelo_time(double x0 = 3.66, double y0 = -1.86, double theta0 = 1.9, double thetaf = 4.0) {
  const double h = 1.0, V = 1.0;
  auto sec = [](double a) { return 1.0 / std::cos(a); };
  auto X = [&](double th, double tf) {
    return h * (0.5 * std::log(std::abs((sec(th) + std::tan(th)) / (sec(tf) + std::tan(tf)))) -
                0.5 * (sec(th) * std::tan(th) - sec(tf) * std::tan(tf)) + sec(tf) * (std::tan(th) - std::tan(tf)));
  };
  auto F = [&](const Eigen::Vector2d& z) {
    return Eigen::Vector2d(X(z(0), z(1)) - x0, h * (sec(z(0)) - sec(z(1))) - y0);
  };
  Eigen::Vector2d z(theta0, thetaf);
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector2d r = F(z);
    if (r.norm() < 1e-15) break;
    Eigen::Matrix2d J;
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d(c) = 1e-7;
      J.col(c) = (F(z + d) - F(z - d)) / 2e-7;
    }
    z -= J.lu().solve(r);
  }
  return (h / V) * (std::tan(z(1)) - std::tan(z(0)));
}

// ---------------------------------------------------------------------------
// Rao's hypersensitive problem: x' = −x³ + u, x(0) = 1, x(t_f) = 1.5,
// min ½∫(x² + u²) dt, t_f = 50 (no closed form: direct and indirect agree).
struct HypersensitivePhase {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = -x(0) * x(0) * x(0) + u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * (x(0) * x(0) + u(0) * u(0));
  }
};

inline OcpProblem make_hypersensitive(double tf = 50.0) {
  OcpProblem ocp;
  PhaseOptions o;
  o.state_names = {"x"};
  ocp.add_phase(make_phase(HypersensitivePhase{}), o);
  Eigen::VectorXd a(1), b(1);
  a << 1.0;
  b << 1.5;
  ocp.set_event(0, make_event(FixedStart{a}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(ReachPosition{b}), EventTime::fixed(tf));
  return ocp;
}

// ---------------------------------------------------------------------------
// Two phases of a double integrator (min ½∫u²) with a fixed interior time
// t = 1 where the position must be 0.8: the Hamiltonian is a different
// non-zero constant in each phase (no free time, so no condition on it).
struct InteriorPoint {
  double position = 0.8;
  int num_constraints() const { return 3; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = xm(0) - position;
    psi(1) = xp(0) - xm(0);
    psi(2) = xp(1) - xm(1);
  }
};

}  // namespace libopt::testing
