// A user's program: links the installed libopt package. It solves the
// shipped orbit transfer by collocation through the back-end API, then
// states a problem of its own — a flat-Earth launch in Cartesian
// coordinates, unbounded states, the thrust angle as the control — and
// solves it with one call and no guess (libopt::solve), checked against
// the direct method alone.
#include <libopt/freed_memory.h>
#include <libopt/indirect.h>
#include <libopt/problems/orbit_raising.h>
#include <libopt/solve.h>
#include <libopt/solvers/collocation.h>

#include <cmath>
#include <iostream>

namespace {

// x'' = a cos θ, y'' = a sin θ − g (constant thrust acceleration a):
// from rest at the origin to altitude h with horizontal speed V and no
// vertical speed, in least time. The optimum follows the linear tangent law.
struct FlatEarthLaunch {
  double a = 3.0, g = 1.0;
  int num_states() const { return 4; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const libopt::Vec<T>& x, const libopt::Vec<T>& u, const libopt::Vec<T>&,
                libopt::Vec<T>& dx) const {
    using std::cos;
    using std::sin;
    dx(0) = x(2);
    dx(1) = x(3);
    dx(2) = a * cos(u(0));
    dx(3) = a * sin(u(0)) - g;
  }
  template <class T>
  T running_cost(const T& t, const libopt::Vec<T>&, const libopt::Vec<T>&, const libopt::Vec<T>&) const {
    return 0.0 * t + 1.0;
  }
};

struct AtRest {
  int num_constraints() const { return 4; }
  template <class T>
  void constraints(const T&, const libopt::Vec<T>&, const libopt::Vec<T>& x, const libopt::Vec<T>&,
                   libopt::Vec<T>& psi) const {
    for (int i = 0; i < 4; ++i) psi(i) = x(i);
  }
};

struct Orbit {
  double h = 0.2, V = 1.0;
  int num_constraints() const { return 3; }
  template <class T>
  void constraints(const T&, const libopt::Vec<T>& x, const libopt::Vec<T>&, const libopt::Vec<T>&,
                   libopt::Vec<T>& psi) const {
    psi(0) = x(1) - h;
    psi(1) = x(2) - V;
    psi(2) = x(3);
  }
};

libopt::OcpProblem flat_earth_launch() {
  libopt::OcpProblem p;
  libopt::PhaseOptions o;
  o.state_names = {"x", "y", "vx", "vy"};
  o.control_names = {"theta"};
  o.angle_controls = {true};
  p.add_phase(libopt::make_phase(FlatEarthLaunch{}), o);
  p.set_event(0, libopt::make_event(AtRest{}), libopt::EventTime::fixed(0.0));
  p.set_event(1, libopt::make_event(Orbit{}), libopt::EventTime::free_time(1.0, 0.01, 10.0));
  return p;
}

}  // namespace

int main() {
  libopt::keep_freed_memory();  // an application's choice, first thing in main
  libopt::IndirectMpbvp bvp(libopt::orbit_raising::make_problem());
  libopt::PhaseGuess guess;
  static_cast<libopt::StateGuess&>(guess) = libopt::orbit_raising::spiral_state_guess();
  guess.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  libopt::CollocationOptions options;
  options.residual_tolerance = 1e-6;
  const libopt::CollocationResult r = libopt::solve_collocation(bvp, bvp.make_guess({guess}), options);
  const auto& y = r.solution.phases[0].y;
  const double r_final = y(0, y.cols() - 1);
  std::cout << "libopt consumer: " << libopt::to_string(r.summary.status) << ", r(t_f) = " << r_final << "\n";
  bool orbit_ok = r.summary.status == libopt::Status::kConverged && std::abs(r_final - 1.5252777) < 1e-5;
  // The same with the five-stage formula: fewer points, the same answer.
  options.scheme = libopt::CollocationScheme::kLobatto5;
  const libopt::CollocationResult r5 = libopt::solve_collocation(bvp, bvp.make_guess({guess}), options);
  const auto& y5 = r5.solution.phases[0].y;
  std::cout << "  five-stage Lobatto: " << r5.summary.brief_report() << "\n";
  orbit_ok = orbit_ok && r5.summary.status == libopt::Status::kConverged &&
             std::abs(y5(0, y5.cols() - 1) - r_final) < 1e-6 && r5.summary.mesh_points < r.summary.mesh_points;
  // On two threads: the same solution, bit for bit.
  options.threads = 2;
  const libopt::CollocationResult r5t = libopt::solve_collocation(bvp, bvp.make_guess({guess}), options);
  std::cout << "  on two threads: " << r5t.summary.brief_report() << "\n";
  orbit_ok = orbit_ok && r5t.summary.threads == 2 && r5t.solution.phases[0].y == y5;

  const libopt::OcpProblem launch = flat_earth_launch();
  const libopt::SolveResult one_call = libopt::solve(launch);
  libopt::SolveOptions direct_only;
  direct_only.method = libopt::SolveMethod::kDirect;
  const libopt::SolveResult direct = libopt::solve(launch, direct_only);
  std::cout << "flat-Earth launch: " << one_call.brief_report() << "\n  direct alone: " << direct.brief_report()
            << "\n";
  if (!one_call.verified) std::cout << one_call.full_report();
  // A guess of states alone (a straight climb): the direct path starts from
  // controls fitted to them (libopt::with_fitted_controls).
  libopt::Guess states_only;
  states_only.event_times = Eigen::Vector2d(0.0, 1.0);
  libopt::GuessPhase climb;
  climb.tau = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  climb.x.resize(4, 11);
  for (int j = 0; j < 11; ++j) {
    const double s = climb.tau(j);
    climb.x.col(j) << 0.5 * s * s, 0.2 * s, s, 0.0;
  }
  states_only.phases = {climb};
  const libopt::Guess fitted = libopt::with_fitted_controls(launch, states_only);
  const libopt::SolveResult from_states = libopt::solve(launch, direct_only, &states_only);
  std::cout << "  from a states-only guess: " << from_states.brief_report() << " (fitted theta at t = 0: "
            << fitted.phases[0].u(0, 0) << ")\n";
  const bool launch_ok = one_call.verified && direct.verified && from_states.verified &&
                         std::abs(one_call.objective - direct.objective) < 1e-6 * one_call.objective &&
                         std::abs(from_states.objective - direct.objective) < 1e-6 * one_call.objective;
  return orbit_ok && launch_ok ? 0 : 1;
}
