#include "ascent_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "libopt/problems/vls/guess.h"
#include "libopt/reachability.h"
#include "libopt/relaxation.h"
#include "libopt/solve.h"
#include "solve_options.h"
#include "dynamic_pressure.h"

namespace vls_ascent {

using namespace libopt;
using vls::Configuration;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, f, a, b, c);
  return buffer;
}

void say(const SolveOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

// Defect tolerance while exploring the feasibility boundary: coarse meshes
// are enough there.
constexpr double kExploreTolerance = 1e-5;

}  // namespace

// Ipopt iterations of a capped solve (the 45 kPa optimum needs far fewer).
constexpr int kCappedIterations = 1000;

// The driver's settings as options of the one-call solve.
libopt::SolveOptions solve_options(const SolveOptions& o) {
  libopt::SolveOptions s;
  if (!parse_solve_method(o.method, &s.method) || s.method == SolveMethod::kAuto)
    throw std::invalid_argument("unknown method '" + o.method + "'");
  s.guess_points = o.guess_nodes;
  s.collocation.residual_tolerance = o.residual_tolerance;
  s.collocation.newton.max_iterations = 40;
  s.shooting.segments_per_phase = o.shooting_segments;
  s.shooting.threads = o.threads;
  s.collocation.threads = o.threads;  // each of these gives the same answer on any count
  s.direct.threads = o.threads;       // (its point evaluations)
  s.direct.nodes = 21;
  s.direct.max_iterations = o.direct_max_iterations;
  if (o.problem.max_dynamic_pressure_pa > 0) {
    // With a dynamic-pressure cap the direct optimum's control rings on
    // the constrained arc (node/midpoint oscillation, docs/vls-ascent.md),
    // and refinement cannot settle it: solve on a fixed, finer mesh; the
    // re-simulation of the control judges the accuracy. An infeasible cap
    // ends at Ipopt's infeasibility exit (no quasi-Newton retry) within a
    // bounded budget; the minimum-violation solve is the evidence.
    s.direct.nodes = 41;
    s.direct.mesh_refinement = false;
    s.direct.retry_infeasible = false;
    s.direct.max_iterations = std::min(o.direct_max_iterations, kCappedIterations);
  }
  s.progress = [&o](const SolveProgress& p) {
    say(o, p.step + ": " + p.message);
    return true;
  };
  return s;
}

void restart_slow_cold_start(const SolveOptions& o, libopt::SolveOptions* s) {
  if (!(o.problem.max_dynamic_pressure_pa > 0)) s->direct.barrier_restart_iterations = 40;
}

// The strategy's steps in words.
std::string strategy_of(const libopt::SolveResult& r) {
  std::string s;
  for (const SolveStep& step : r.steps) {
    if (step.method.rfind("verify", 0) == 0) continue;
    s += (s.empty() ? "" : ", then ") + step.method;
  }
  return s;
}

namespace {

double last_stage_propellant_used(const OcpTrajectory& tr) {
  const auto& last = tr.phases.back();
  return last.x(4, 0) - last.x(4, last.x.cols() - 1);
}

// The evaluation counts of a result.
void count(const libopt::SolveResult& r, AscentResult* out) {
  out->iterations += r.iterations();
  out->evaluations.rhs += r.function_evaluations();
  out->evaluations.jacobian += r.jacobian_evaluations();
  out->evaluations.hessian += r.hessian_evaluations();
  for (const SolveStep& step : r.steps)
    if (step.method.find("homotopy") != std::string::npos) ++out->continuation_steps;
}

// The library's verification in the driver's terms, plus the VLS checks:
// the last stage burns no more propellant than it has, and the peak
// dynamic pressure (on the points and on the dense re-simulation).
Verification vls_verification(const Configuration& c, const libopt::SolveResult& r) {
  Verification v;
  const libopt::Verification& lv = r.verification;
  v.checks = lv.checks;
  if (const VerificationCheck* e = lv.find("event_residual")) v.boundary_residual_max = e->value;
  v.hamiltonian_max_abs = r.trajectory.max_abs_hamiltonian;
  v.min_hamiltonian_curvature = r.trajectory.min_hamiltonian_curvature;
  if (!lv.resimulated_end_states.empty() && lv.resimulated_end_states.back().size() == 5) {
    const Eigen::VectorXd& x = lv.resimulated_end_states.back();
    v.resimulation_error_r_m = x(0) - c.mission.target_radius_m;
    v.resimulation_error_u_mps = x(2);
    v.resimulation_error_v_mps = x(3) - std::sqrt(c.environment.mu / c.mission.target_radius_m);
  }
  v.last_stage_propellant_used_kg = last_stage_propellant_used(r.trajectory);
  v.last_stage_propellant_kg = c.stages.back().propellant_kg;
  v.max_dynamic_pressure_pa = max_dynamic_pressure(c, r.trajectory);
  for (const PhaseTrajectory& dense : lv.resimulated)
    for (Eigen::Index j = 0; j < dense.x.cols(); ++j)
      v.max_dynamic_pressure_pa = std::max(v.max_dynamic_pressure_pa, dynamic_pressure(c, dense.x.col(j)));
  std::ostringstream f;
  if (!lv.passed) f << lv.failures() << "; ";
  if (v.last_stage_propellant_used_kg > v.last_stage_propellant_kg * (1.0 + 1e-9))
    f << fmt("the last stage burns %.1f kg of its %.1f kg; ", v.last_stage_propellant_used_kg,
             v.last_stage_propellant_kg);
  v.failures = f.str();
  v.passed = v.failures.empty();
  return v;
}

// Status and message of a solved ascent from its verification: an indirect
// optimum above the dynamic-pressure cap is not the capped problem's.
void judge(const SolveOptions& o, bool indirect, AscentResult* result) {
  const double cap = o.problem.max_dynamic_pressure_pa;
  if (indirect && cap > 0 && result->verification.max_dynamic_pressure_pa > cap * (1.0 + 1e-3)) {
    // q <= q_max is a state constraint; the indirect path here has no
    // junction conditions for constrained arcs, so it cannot enforce it.
    result->status = Status::kUnverified;
    result->message = fmt("the optimum peaks at a dynamic pressure of %.0f Pa, above the cap of %.0f Pa: ",
                          result->verification.max_dynamic_pressure_pa, cap) +
                      "the indirect methods cannot enforce a dynamic-pressure cap (a state path "
                      "constraint); the direct method can";
  } else if (result->verification.passed) {
    result->status = Status::kConverged;
    result->message = std::string(indirect ? "converged and verified" : "converged (direct) and verified by re-simulation") +
                      (cap > 0 && indirect ? fmt("; the dynamic-pressure cap of %.0f Pa is inactive", cap) : "");
  } else {
    result->status = Status::kUnverified;
    result->message = "converged but not verified: " + result->verification.failures;
  }
}

// The optimum of `c` by the indirect path from the cold start (libopt::solve:
// collocation, else continuation from the vacuum problem along aero_scale).
libopt::SolveResult indirect_optimum(const Configuration& c, const SolveOptions& o, double tolerance) {
  const OcpProblem problem = vls::make_problem(c, o.problem);
  libopt::SolveOptions s = solve_options(o);
  s.method = SolveMethod::kCollocation;
  s.collocation.residual_tolerance = tolerance;
  const Guess guess = vls::cold_start_guess(c, problem, o.guess_nodes);
  return libopt::solve(problem, s, &guess);
}

// The indirect optimum's trajectory converged (verified or not: an
// unreachable target shows as a bound the optimum violates).
bool has_indirect_optimum(const libopt::SolveResult& r) {
  return r.method == "collocation" && !r.trajectory.phases.empty() && r.trajectory.ok;
}

// The vehicle with its last stage's mass flow scaled from a quarter (at
// the same thrust: a much higher exhaust velocity, as in the thesis' own
// setting) at s = 0 to the real flow at s = 1.
Configuration with_last_flow(const Configuration& c, double s) {
  Configuration out = c;
  out.stages.back().mass_flow_kgps = c.stages.back().mass_flow_kgps * (0.25 + 0.75 * s);
  return out;
}

// The closest reachable final state (libopt::closest_reachable: the
// orbit-insertion conditions on r, u, v as a scaled least-squares penalty,
// solved by direct transcription, which enforces every stage's propellant
// bound), from the cold-start guess.
void closest_reachable_state(const Configuration& c, const SolveOptions& o, Reachability& reach,
                             AscentResult* out) {
  const OcpProblem ocp = vls::make_problem(c, o.problem);
  const Guess guess = vls::cold_start_guess(c, ocp, o.guess_nodes);
  const libopt::Reachability closest = closest_reachable(ocp, ocp.num_events() - 1, solve_options(o), &guess);
  const libopt::SolveResult& d = closest.closest;
  count(d, out);
  reach.closest_status = closest.status;
  reach.closest_message = closest.message;
  if (reach.closest_status != Status::kConverged) return;
  const Eigen::MatrixXd& x = d.trajectory.phases.back().x;
  const Eigen::Index j = x.cols() - 1;
  reach.closest_converged = true;
  reach.closest_time_s = d.trajectory.event_times(d.trajectory.event_times.size() - 1);
  reach.closest_r_m = x(0, j);
  reach.closest_u_mps = x(2, j);
  reach.closest_v_mps = x(3, j);
  reach.closest_mass_kg = x(4, j);
  reach.miss_r_m = closest.miss(0);
  reach.miss_u_mps = closest.miss(1);
  reach.miss_v_mps = closest.miss(2);
}

// No optimum for the vehicle as given: walk the last stage's mass flow in
// from the relaxed vehicle (s = 0) and watch the propellant the optimum
// burns; where it exceeds what the stage has, the vehicle stops reaching
// the target. Each step warm-starts from the last (libopt::solve with the
// previous result as its guess); the step grows on success and is halved
// on failure.
void flow_boundary(const Configuration& config, const SolveOptions& o, Reachability& reach, AscentResult* out) {
  say(o, "no optimum for the vehicle as given; continuation in the last stage's mass flow");
  libopt::SolveOptions s = solve_options(o);
  s.method = SolveMethod::kCollocation;
  s.collocation.residual_tolerance = kExploreTolerance;
  s.verify.check_resimulation = false;
  libopt::SolveResult last = indirect_optimum(with_last_flow(config, 0.0), o, kExploreTolerance);
  count(last, out);
  if (!has_indirect_optimum(last)) return;
  double s_prev = 0.0, used_prev = last_stage_propellant_used(last.trajectory), step = 0.1;
  const double k_target = config.stages.back().mass_flow_kgps;
  while (s_prev < 1.0) {
    const double s_next = std::min(1.0, s_prev + step);
    const Configuration cs = with_last_flow(config, s_next);
    const OcpProblem problem = vls::make_problem(cs, o.problem);
    const Guess guess = to_guess(problem, last);
    const libopt::SolveResult r = libopt::solve(problem, s, &guess);
    count(r, out);
    ++out->continuation_steps;
    if (!has_indirect_optimum(r)) {
      step *= 0.5;
      if (step < 1e-4) {
        reach.unreachable = true;
        reach.evidence =
            fmt("continuation in the last stage's mass flow found no solution beyond %.3f kg/s (step underflow); ",
                with_last_flow(config, s_prev).stages.back().mass_flow_kgps) +
            fmt("the vehicle's flow is %.2f kg/s.", k_target);
        return;
      }
      continue;
    }
    const double used = last_stage_propellant_used(r.trajectory);
    say(o, fmt("  last-stage flow %.3f kg/s: the optimum burns %.1f kg", cs.stages.back().mass_flow_kgps, used));
    if (used > reach.propellant_available_kg) {
      // Interpolate the flow at which the optimum burns exactly the load.
      const double w = (reach.propellant_available_kg - used_prev) / (used - used_prev);
      const double k_boundary =
          with_last_flow(config, s_prev + w * (s_next - s_prev)).stages.back().mass_flow_kgps;
      reach.unreachable = true;
      reach.propellant_needed_kg = used;
      reach.evidence =
          fmt("the minimum-propellant ascent burns more last-stage propellant than the %.0f kg loaded "
              "once the last stage's mass flow exceeds about %.2f kg/s ",
              reach.propellant_available_kg, k_boundary) +
          fmt("(continuation in the flow from %.2f kg/s; at %.2f kg/s it already burns %.0f kg); ",
              with_last_flow(config, 0).stages.back().mass_flow_kgps, cs.stages.back().mass_flow_kgps, used) +
          fmt("the vehicle's flow is %.2f kg/s.", k_target);
      return;
    }
    s_prev = s_next;
    used_prev = used;
    last = r;
    step = std::min(2.0 * step, 0.5);
  }
}

AscentResult solve_strategy(const Configuration& config, const SolveOptions& o);

// Weight of m_f beside the peak violation in the minimum-violation solve:
// small, so that it only picks the best control of the smallest peak.
constexpr double kPeakObjectiveWeight = 1e-4;
constexpr double kPeakReferencePa = 1e4;

// The smallest peak dynamic pressure the vehicle can fly to the target
// orbit (libopt::relax_path_constraints), on the first mesh of the direct
// path (no refinement: the evidence is the peak, found in seconds).
void minimum_peak_dynamic_pressure(const Configuration& c, const SolveOptions& o, AscentResult* out) {
  CapFeasibility& f = out->cap;
  f.checked = true;
  f.cap_pa = o.problem.max_dynamic_pressure_pa;
  // Posed as q/q_ref − 1 ≤ s with s ≥ −1 (s the smallest peak, also below
  // q_ref), q_ref no smaller than 10 kPa so that s stays O(1) for any cap.
  vls::AscentOptions reference = o.problem;
  reference.max_dynamic_pressure_pa = std::max(f.cap_pa, kPeakReferencePa);
  const OcpProblem capped = vls::make_problem(c, reference);
  int s_index = -1;
  const OcpProblem relaxed = relax_path_constraints(capped, kPeakObjectiveWeight, &s_index, -1.0);
  libopt::SolveOptions s = solve_options(o);
  s.method = SolveMethod::kDirect;
  s.direct.mesh_refinement = false;
  s.direct.nodes = 21;  // the peak to a few per cent is the evidence, not the trajectory
  s.control_rate_weights.clear();  // likewise: a ringing control does not change the peak much
  const Guess guess = vls::cold_start_guess(c, relaxed, o.guess_nodes);
  say(o, "dynamic-pressure cap: minimum-violation solve for the smallest achievable peak");
  const libopt::SolveResult r = libopt::solve(relaxed, s, &guess);
  count(r, out);
  const SolveStep step = r.steps.empty() ? SolveStep{} : r.steps.front();
  f.status = r.trajectory.phases.empty() ? r.status : step.status;
  f.message = r.trajectory.phases.empty() ? r.message : step.message;
  if (f.status != Status::kConverged) return;
  const double sv = r.trajectory.parameters(s_index);
  f.min_peak_pa = reference.max_dynamic_pressure_pa * (1.0 + sv);
  f.min_peak_dense_pa = max_dynamic_pressure(c, r.trajectory);
  for (const PhaseTrajectory& dense : r.verification.resimulated)
    for (Eigen::Index j = 0; j < dense.x.cols(); ++j)
      f.min_peak_dense_pa = std::max(f.min_peak_dense_pa, dynamic_pressure(c, dense.x.col(j)));
  const auto& last = r.trajectory.phases.back().x;
  f.final_time_s = r.trajectory.event_times(r.trajectory.event_times.size() - 1);
  f.final_mass_kg = last(4, last.cols() - 1);
  // Infeasible beyond what verify's re-simulation allows a path constraint.
  f.infeasible = f.min_peak_pa > f.cap_pa * (1.0 + s.verify.resimulated_path_constraint);
  f.evidence = fmt("the smallest peak dynamic pressure on any ascent to the target orbit is %.0f Pa "
                   "(minimum-violation solve: q/q_ref - 1 <= s at every point, s minimised, direct "
                   "transcription on 21 nodes per phase; %.0f Pa on its dense re-simulation), ",
                   f.min_peak_pa, f.min_peak_dense_pa) +
               fmt("against a cap of %.6g Pa; that ascent reaches the orbit at t = %.1f s", f.cap_pa,
                   f.final_time_s) +
               fmt(" with m = %.1f kg.", f.final_mass_kg);
}

// The direct solve of a capped problem ended without a solution (Ipopt
// infeasible, or its iteration budget spent).
bool cap_not_met(const SolveOptions& o, const libopt::SolveResult& r) {
  if (!(o.problem.max_dynamic_pressure_pa > 0) || r.steps.empty()) return false;
  const SolveStep& first = r.steps.front();
  return first.method == "direct" && first.status != Status::kConverged && first.status != Status::kMeshLimit &&
         first.status != Status::kInvalidInput && first.status != Status::kUserAbort;
}

// The requested method's solve of `c`, as an AscentResult. A dynamic-
// pressure cap is checked first: the smallest achievable peak takes
// seconds, while the capped solve of a cap the vehicle cannot fly spends
// its whole iteration budget before it gives up.
AscentResult solve_as_requested(const Configuration& c, const SolveOptions& o, AscentResult result) {
  if (o.problem.max_dynamic_pressure_pa > 0) {
    minimum_peak_dynamic_pressure(c, o, &result);
    if (result.cap.infeasible) {
      result.status = Status::kInfeasible;
      result.strategy = "minimum-violation solve (smallest achievable peak dynamic pressure)";
      result.message = "dynamic-pressure cap infeasible: " + result.cap.evidence;
      return result;
    }
  }
  const OcpProblem problem = vls::make_problem(c, o.problem);
  libopt::SolveOptions s = solve_options(o);
  restart_slow_cold_start(o, &s);  // from the cold start below
  const Guess guess = vls::cold_start_guess(c, problem, o.guess_nodes);
  libopt::SolveResult r = libopt::solve(problem, s, &guess);
  count(r, &result);
  result.strategy = (result.cap.checked ? "minimum-violation solve (the cap can be flown), then " : "") +
                    strategy_of(r);
  if (cap_not_met(o, r)) {
    const std::string note = result.cap.status == Status::kConverged
                                 ? fmt(" (the minimum-violation solve finds a peak of %.0f Pa within the cap)",
                                       result.cap.min_peak_pa)
                                 : " (the minimum-violation solve ended " + to_string(result.cap.status) + ": " +
                                       result.cap.message + ")";
    result.status = r.status;
    result.message = "direct: " + r.steps.front().message + note;
    return result;
  }
  if (r.trajectory.phases.empty()) {
    result.status = r.status;
    result.message = r.message;
    return result;
  }
  result.trajectory = r.trajectory;
  result.verification = vls_verification(c, r);
  judge(o, r.method == "collocation" || r.method == "shooting", &result);
  return result;
}

}  // namespace

AscentResult solve_ascent(const Configuration& config, const SolveOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  AscentResult result = solve_strategy(config, o);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

AscentResult solve_strategy(const Configuration& config, const SolveOptions& o) {
  vls::validate(config);
  AscentResult result;
  result.config = config;
  Reachability& reach = result.reachability;
  reach.budget = vls::delta_v_budget(config);
  reach.propellant_available_kg = config.stages.back().propellant_kg;
  say(o, fmt("delta-v budget: ideal %.0f m/s, needed before losses %.0f m/s", reach.budget.ideal_mps,
             reach.budget.required_mps));
  const bool direct = o.method == "direct" || o.method == "direct+indirect";
  if (direct) return solve_as_requested(config, o, result);

  // The indirect optimum first: an unreachable target shows as an optimum
  // that burns more last-stage propellant than loaded, or as none at all.
  const libopt::SolveResult optimum = indirect_optimum(config, o, o.residual_tolerance);
  count(optimum, &result);
  if (!has_indirect_optimum(optimum)) {
    flow_boundary(config, o, reach, &result);
  } else if (last_stage_propellant_used(optimum.trajectory) > reach.propellant_available_kg * (1.0 + 1e-9)) {
    reach.unreachable = true;
    reach.propellant_needed_kg = last_stage_propellant_used(optimum.trajectory);
    reach.evidence = fmt("the minimum-propellant ascent burns %.1f kg of the last stage, which has %.1f kg.",
                         reach.propellant_needed_kg, reach.propellant_available_kg);
  }
  if (reach.unreachable) {
    closest_reachable_state(config, o, reach, &result);
    result.status = Status::kUnreachable;
    result.strategy = strategy_of(optimum);
    result.message = "target orbit unreachable: " + reach.evidence +
                     fmt(" Ideal delta-v %.0f m/s vs %.0f m/s needed before losses.", reach.budget.ideal_mps,
                         reach.budget.required_mps);
    return result;
  }
  if (!has_indirect_optimum(optimum)) {
    result.status = optimum.status;
    result.message = optimum.message;
    result.strategy = strategy_of(optimum);
    return result;
  }
  if (o.method == "collocation") {
    // The optimum found is the answer: report it without solving again.
    result.strategy = strategy_of(optimum);
    result.trajectory = optimum.trajectory;
    result.verification = vls_verification(config, optimum);
    judge(o, true, &result);
    return result;
  }
  // Shooting: from the collocation optimum.
  const OcpProblem problem = vls::make_problem(config, o.problem);
  libopt::SolveOptions s = solve_options(o);
  const Guess warm = to_guess(problem, optimum);
  const libopt::SolveResult r = libopt::solve(problem, s, &warm);
  count(r, &result);
  result.strategy = strategy_of(optimum) + ", then " + strategy_of(r);
  if (r.trajectory.phases.empty()) {
    result.status = r.status;
    result.message = "multiple shooting: " + r.message;
    return result;
  }
  result.trajectory = r.trajectory;
  result.verification = vls_verification(config, r);
  judge(o, true, &result);
  return result;
}

}  // namespace

}  // namespace vls_ascent
