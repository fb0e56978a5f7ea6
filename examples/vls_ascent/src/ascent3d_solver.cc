#include "ascent3d_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "libopt/relaxation.h"
#include "libopt/solve.h"
#include "solve_options.h"

namespace vls_ascent {

using namespace libopt;
using vls::Configuration;

namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[320];
  std::snprintf(buffer, sizeof buffer, f, a, b, c, d);
  return buffer;
}

void say(const SolveOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

// As the planar minimum-violation solve (ascent_solver.cc): the objective
// keeps a small weight so that the closest point's control is unique.
constexpr double kMissObjectiveWeight = 1e-4;

vls::Ascent3dOptions problem_options(const SolveOptions& o, const Mission3d& m) {
  vls::Ascent3dOptions a(o.problem);
  a.pad_velocity = m.pad_velocity;
  return a;
}

OcpProblem ascent_problem(const Configuration& c, const SolveOptions& o, const Mission3d& m) {
  return vls::make_problem_3d(c, problem_options(o, m), m.inclination_rad, m.target_radius_m);
}

Guess cold_guess(const Configuration& c, const OcpProblem& problem, const SolveOptions& o, const Mission3d& m) {
  return vls::initial_guess_3d(c, problem, m.inclination_rad, m.target_radius_m, problem_options(o, m),
                               m.branch, o.guess_nodes);
}

// A guess made for the ascent or for its minimum-violation form fits the
// other but for the insertion event's multipliers (4 against none): drop
// them when they do not fit, then the costates.
Guess fitted(Guess g, const OcpProblem& problem) {
  if (!g.validate(problem).empty()) g.nu.clear();
  if (!g.validate(problem).empty())
    for (GuessPhase& p : g.phases) p.lambda.resize(0, 0);
  const std::string why = g.validate(problem);
  if (!why.empty()) throw std::invalid_argument("warm start does not fit the 3-D ascent: " + why);
  return g;
}

void count(const libopt::SolveResult& r, Ascent3dResult* out) {
  out->iterations += r.iterations();
  out->evaluations.rhs += r.function_evaluations();
  out->evaluations.jacobian += r.jacobian_evaluations();
  out->evaluations.hessian += r.hessian_evaluations();
  ++out->solves;
}

void add_strategy(Ascent3dResult* out, const std::string& what) {
  out->strategy += (out->strategy.empty() ? "" : "; ") + what;
}

// A trajectory of the ascent that meets every constraint (it may still
// fail an accuracy or optimality check, and is then reported unverified).
bool feasible(const libopt::SolveResult& r) {
  if (r.trajectory.phases.empty() || !r.trajectory.ok) return false;
  for (const VerificationCheck& c : r.verification.checks) {
    if (c.passed) continue;
    for (const char* name : {"event_residual", "path_constraints", "bounds", "trajectory"})
      if (c.name.rfind(name, 0) == 0) return false;
  }
  return true;
}

double max_dynamic_pressure_3d(const Configuration& c, const OcpTrajectory& tr,
                               const std::vector<PhaseTrajectory>& dense) {
  vls::AscentPhase3d phase;
  phase.env = c.environment;
  double q = 0.0;
  auto scan = [&](const std::vector<PhaseTrajectory>& phases) {
    for (const PhaseTrajectory& p : phases)
      for (Eigen::Index j = 0; j < p.x.cols(); ++j) {
        const Vec<double> x = p.x.col(j);
        q = std::max(q, phase.dynamic_pressure(x));
      }
  };
  scan(tr.phases);
  scan(dense);
  return q;
}

Verification3d verification_3d(const Configuration& c, const Mission3d& m, const libopt::SolveResult& r) {
  Verification3d v;
  const libopt::Verification& lv = r.verification;
  if (const VerificationCheck* e = lv.find("event_residual")) v.boundary_residual_max = e->value;
  v.hamiltonian_max_abs = r.trajectory.max_abs_hamiltonian;
  v.min_hamiltonian_curvature = r.trajectory.min_hamiltonian_curvature;
  if (!lv.resimulated_end_states.empty() && lv.resimulated_end_states.back().size() == vls::kStates3d)
    v.resimulation = orbit_miss(c, m, lv.resimulated_end_states.back());
  const Eigen::MatrixXd& x = r.trajectory.phases.back().x;
  v.inclination_deg = vls::orbit_inclination(x.col(x.cols() - 1)) * kDeg;
  v.last_stage_propellant_used_kg = x(6, 0) - x(6, x.cols() - 1);
  v.last_stage_propellant_kg = c.stages.back().propellant_kg;
  v.max_dynamic_pressure_pa = max_dynamic_pressure_3d(c, r.trajectory, lv.resimulated);
  v.checks = lv.checks;
  std::ostringstream f;
  if (!lv.passed) f << lv.failures() << "; ";
  if (v.last_stage_propellant_used_kg > v.last_stage_propellant_kg * (1.0 + 1e-9))
    f << fmt("the last stage burns %.1f kg of its %.1f kg; ", v.last_stage_propellant_used_kg,
             v.last_stage_propellant_kg);
  v.failures = f.str();
  v.passed = v.failures.empty();
  return v;
}

// The requested method on the ascent from `guess`. "collocation" and
// "shooting" need costates to start the indirect path: from a guess
// without them (the cold start, a direct neighbour) the direct solution's
// estimates start it (the handoff).
libopt::SolveResult solve_requested(const OcpProblem& problem, const SolveOptions& o, const Guess& guess,
                                    Ascent3dResult* out, const std::string& from, bool warm) {
  libopt::SolveOptions s = solve_options(o);
  // The iteration cap (SolveOptions::direct_max_iterations) is for warm
  // starts, which converge in tens of iterations unless the orbit is out
  // of reach; a cold start may need thousands.
  if (!warm) s.direct.max_iterations = std::max(o.direct_max_iterations, DirectOptions{}.max_iterations);
  if (!warm) restart_slow_cold_start(o, &s);
  const bool indirect = o.method == "collocation" || o.method == "shooting";
  if (indirect) s.method = guess.has_costates() ? SolveMethod::kCollocation : SolveMethod::kDirectThenCollocation;
  libopt::SolveResult r = libopt::solve(problem, s, &guess);
  count(r, out);
  add_strategy(out, from + ": " + strategy_of(r));
  if (o.method == "shooting" && (r.method == "collocation") && feasible(r)) {
    s.method = SolveMethod::kShooting;
    const Guess warm = to_guess(problem, r);
    libopt::SolveResult sh = libopt::solve(problem, s, &warm);
    count(sh, out);
    add_strategy(out, "from collocation: " + strategy_of(sh));
    if (feasible(sh)) return sh;
    out->message = "multiple shooting: " + sh.message;
  }
  return r;
}

// Takes a feasible ascent as the result.
void take(const Configuration& c, const Mission3d& m, const SolveOptions& o, const OcpProblem& problem,
          const libopt::SolveResult& r, bool warm, Ascent3dResult* out) {
  out->trajectory = r.trajectory;
  out->method = r.method;
  out->warm_started = warm;
  out->verification = verification_3d(c, m, r);
  try {
    out->launch_azimuth_deg = vls::launch_azimuth(c.environment, r.trajectory) * kDeg;
  } catch (const std::invalid_argument&) {
    out->launch_azimuth_deg = std::numeric_limits<double>::quiet_NaN();
  }
  const bool indirect = r.method == "collocation" || r.method == "shooting";
  const double cap = o.problem.max_dynamic_pressure_pa;
  if (indirect && cap > 0 && out->verification.max_dynamic_pressure_pa > cap * (1.0 + 1e-3)) {
    out->status = Status::kUnverified;
    out->message = fmt("the optimum peaks at a dynamic pressure of %.0f Pa, above the cap of %.0f Pa: ",
                       out->verification.max_dynamic_pressure_pa, cap) +
                   "the indirect methods cannot enforce a dynamic-pressure cap; the direct method can";
  } else if (out->verification.passed) {
    out->status = Status::kConverged;
    out->message = indirect ? "converged and verified" : "converged (direct) and verified by re-simulation";
  } else {
    out->status = Status::kUnverified;
    out->message = "converged but not verified: " + out->verification.failures;
  }
  out->solution = {to_guess(problem, r), false};
}

// The minimum-violation solve from `guess`; fills out->closest.
Guess closest_state(const Configuration& c, const Mission3d& m, const SolveOptions& o, const OcpProblem& relaxed,
                    const Guess& guess, Ascent3dResult* out, const std::string& from) {
  libopt::SolveOptions s = solve_options(o);
  s.method = SolveMethod::kDirect;
  s.verify.check_resimulation = false;  // the closest point, not its accuracy, is the evidence
  // Always feasible: no cap (the cap is there to stop infeasible solves early).
  s.direct.max_iterations = std::max(o.direct_max_iterations, DirectOptions{}.max_iterations);
  const Guess g = fitted(guess, relaxed);
  const libopt::SolveResult d = libopt::solve(relaxed, s, &g);
  count(d, out);
  add_strategy(out, from + ": minimum-violation " + strategy_of(d));
  Closest3d& cl = out->closest;
  const SolveStep step = d.steps.empty() ? SolveStep{} : d.steps.front();
  cl.status = d.trajectory.phases.empty() ? d.status : step.status;
  cl.message = d.trajectory.phases.empty() ? d.message : step.message;
  // A mesh whose error estimate would not settle still locates the
  // closest state far more precisely than kUnreachableMiss.
  cl.converged = cl.status == Status::kConverged || (cl.status == Status::kMeshLimit && !d.trajectory.phases.empty());
  if (!cl.converged) return Guess{};
  const Eigen::MatrixXd& x = d.trajectory.phases.back().x;
  const Eigen::VectorXd xf = x.col(x.cols() - 1);
  cl.time_s = d.trajectory.event_times(d.trajectory.event_times.size() - 1);
  cl.mass_kg = xf(6);
  cl.radius_m = xf.head<3>().norm();
  cl.speed_mps = xf.segment<3>(3).norm();
  cl.inclination_deg = vls::orbit_inclination(xf) * kDeg;
  cl.miss = orbit_miss(c, m, xf);
  return to_guess(relaxed, d);
}

Ascent3dResult solve_strategy(const Configuration& config, const Mission3d& m, const SolveOptions& o,
                              const WarmStart3d* warm) {
  Ascent3dResult out;
  out.config = config;
  out.config.mission.target_radius_m = m.target_radius_m;
  out.mission = m;
  const OcpProblem problem = ascent_problem(config, o, m);
  const Guess cold = cold_guess(config, problem, o, m);
  const bool warm_ascent = warm && !warm->relaxed && !warm->guess.phases.empty();
  const bool warm_relaxed = warm && warm->relaxed && !warm->guess.phases.empty();
  std::string last_message;

  // 1. The ascent, from the warm start when it is one of the ascent.
  if (!warm_relaxed) {
    say(o, warm_ascent ? "3-D ascent from the warm start" : "3-D ascent from the cold-start guess");
    const libopt::SolveResult r =
        solve_requested(problem, o, warm_ascent ? fitted(warm->guess, problem) : cold, &out,
                        warm_ascent ? "warm" : "cold", warm_ascent);
    if (feasible(r)) {
      take(config, m, o, problem, r, warm_ascent, &out);
      return out;
    }
    last_message = r.message;
  }
  // 2. The closest reachable state.
  say(o, "no feasible ascent; minimum-violation solve (closest reachable state)");
  const OcpProblem relaxed = relax_event_constraints(problem, problem.num_events() - 1, {}, kMissObjectiveWeight);
  const bool from_warm = warm_ascent || warm_relaxed;
  const Guess closest = closest_state(config, m, o, relaxed, from_warm ? warm->guess : cold, &out,
                                      from_warm ? "warm" : "cold");
  const Closest3d& cl = out.closest;
  if (cl.converged && cl.miss.scaled_max > kUnreachableMiss) {
    out.unreachable = true;
    out.status = Status::kUnreachable;
    out.evidence =
        fmt("the closest reachable state (minimum-violation solve, direct) misses the orbit by %.0f m in "
            "radius, %.1f m/s in speed, %.1f m/s radially and %.3f deg in inclination",
            cl.miss.radius_m, cl.miss.speed_mps, cl.miss.radial_velocity_mps, cl.miss.inclination_deg) +
        fmt(" (scaled %.2e > %.0e), with the last stage burned out at t = %.1f s", cl.miss.scaled_max,
            kUnreachableMiss, cl.time_s);
    out.message = "target orbit unreachable: " + out.evidence;
    out.solution = {closest, true};
    return out;
  }
  // 3. Reachable after all: the ascent from the closest state's solution.
  if (cl.converged) {
    say(o, "the closest state is on the orbit: 3-D ascent from the minimum-violation solution");
    const libopt::SolveResult r = solve_requested(problem, o, fitted(closest, problem), &out, "from minimum-violation", true);
    if (feasible(r)) {
      take(config, m, o, problem, r, from_warm, &out);
      return out;
    }
    last_message = r.message;
  } else {
    last_message = "minimum-violation solve: " + cl.message;
  }
  // 4. The cold start, when everything so far descended from the warm start.
  if (from_warm) {
    say(o, "warm starts failed; 3-D ascent from the cold-start guess");
    const libopt::SolveResult r = solve_requested(problem, o, cold, &out, "cold", false);
    if (feasible(r)) {
      take(config, m, o, problem, r, false, &out);
      return out;
    }
    last_message = r.message;
  }
  out.status = Status::kSolverFailure;
  out.message = "no feasible ascent found: " + last_message;
  return out;
}

}  // namespace

OrbitMiss orbit_miss(const Configuration& c, const Mission3d& m, const Eigen::VectorXd& x) {
  OrbitMiss miss;
  const Eigen::Vector3d r = x.head<3>(), v = x.segment<3>(3);
  const double vc = std::sqrt(c.environment.mu / m.target_radius_m);
  miss.radius_m = r.norm() - m.target_radius_m;
  miss.radial_velocity_mps = r.dot(v) / r.norm();
  miss.speed_mps = v.norm() - vc;
  miss.inclination_deg = (vls::orbit_inclination(x) - m.inclination_rad) * kDeg;
  // The insertion conditions as the problem states them, in its scales.
  vls::TargetOrbit3d target;
  target.radius = m.target_radius_m;
  target.mu = c.environment.mu;
  target.cos_inclination = std::cos(m.inclination_rad);
  Vec<double> psi(4);
  const Vec<double> xv = x;
  target.constraints(0.0, xv, xv, Vec<double>(), psi);
  const double scale[4] = {1e6, 1e3, 1e3, 1e3};
  for (int i = 0; i < 4; ++i) miss.scaled_max = std::max(miss.scaled_max, std::abs(psi(i)) / scale[i]);
  return miss;
}

Ascent3dResult solve_ascent_3d(const Configuration& config, const Mission3d& mission, const SolveOptions& options,
                               const WarmStart3d* warm) {
  const auto start = std::chrono::steady_clock::now();
  vls::validate(config);
  vls::check_inclination(config, mission.inclination_rad);
  Ascent3dResult result = solve_strategy(config, mission, options, warm);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vls_ascent
