#include "libopt/problems/sounding_rocket.h"

#include <cmath>

#include "libopt/event.h"
#include "libopt/phase.h"
#include "libopt/switching.h"

namespace libopt::sounding_rocket {

double Data::max_thrust() const { return thrust_ratio * m0 * g0; }
double Data::exhaust_speed() const { return exhaust_ratio * std::sqrt(g0 * radius); }
double Data::drag_coefficient() const { return drag_ratio * m0 / radius; }
double Data::scale_height() const { return radius / scale_height_ratio; }
double Data::burnout_mass() const { return mf_ratio * m0; }

namespace {

struct Flight {
  double R, g0, c, k, Hs;
  int num_states() const { return 3; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& f) const {
    using std::exp;
    const T drag = k * exp(-x(0) / Hs) * x(1) * x(1);
    const T r = R / (R + x(0));
    f(0) = x(1);
    f(1) = (u(0) - drag) / x(2) - g0 * r * r;
    f(2) = -u(0) / c;
  }
};

struct Launch {
  double m0;
  int num_constraints() const { return 3; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
    psi(1) = x(1);
    psi(2) = x(2) - m0;
  }
};

struct Burnout {
  double mf;
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(2) - mf;
  }
  template <class T>
  T cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return -x(0);
  }
};

}  // namespace

OcpProblem make_problem(const Data& d) {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "flight";
  o.state_names = {"h", "v", "m"};
  o.control_names = {"T"};
  o.state_scale = Eigen::Vector3d(1e4, 1e3, 1e3);
  o.control_lower = Eigen::VectorXd::Constant(1, 0.0);
  o.control_upper = Eigen::VectorXd::Constant(1, d.max_thrust());
  ocp.add_phase(make_switching_phase(Flight{d.radius, d.g0, d.exhaust_speed(), d.drag_coefficient(), d.scale_height()}),
                o);
  EventOptions start, end;
  start.name = "launch";
  start.constraint_scale = Eigen::Vector3d(1e4, 1e3, 1e3);
  end.name = "burnout and apogee";
  end.constraint_scale = Eigen::VectorXd::Constant(1, 1e3);
  ocp.set_event(0, make_event(Launch{d.m0}), EventTime::fixed(0.0), start);
  ocp.set_event(1, make_event(Burnout{d.burnout_mass()}), EventTime::free_time(150.0, 10.0, 1000.0), end);
  ocp.set_time_scale(100.0);
  ocp.set_cost_scale(1e4);
  return ocp;
}

}  // namespace libopt::sounding_rocket
