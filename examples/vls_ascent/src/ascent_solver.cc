#include "ascent_solver.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "libopt/problems/vls/guess.h"
#include "libopt/relaxation.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/continuation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/shooting.h"
#include "resimulation.h"

namespace vls_ascent {

using namespace libopt;
using vls::Configuration;

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, f, a, b, c);
  return buffer;
}

// Defect tolerance while exploring (continuation steps, feasibility
// boundary): coarse meshes are enough there; the answer is refined after.
constexpr double kExploreTolerance = 1e-5;

void say(const SolveOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

// Cold start: the problem's state guess, costates a constant.
MpbvpSolution cold_guess(const IndirectMpbvp& bvp, const Configuration& c, int nodes) {
  const std::vector<StateGuess> states = vls::initial_state_guess(c, bvp.problem(), nodes);
  std::vector<PhaseGuess> guesses;
  for (const StateGuess& s : states) {
    PhaseGuess g;
    g.tau = s.tau;
    g.x = s.x;
    g.lambda = (Eigen::VectorXd(5) << -1.0, 0.0, -1.0, -1.0, 0.0).finished();
    guesses.push_back(g);
  }
  return bvp.make_guess(guesses);
}

// Every solve of one solve_ascent call adds its evaluation counts here
// (the benchmark harness reports them).
thread_local Evaluations* evaluations = nullptr;

void count(std::int64_t rhs, std::int64_t jacobian, std::int64_t hessian = 0) {
  if (!evaluations) return;
  evaluations->rhs += rhs;
  evaluations->jacobian += jacobian;
  evaluations->hessian += hessian;
}

CorrectorResult collocate(const Mpbvp& problem, const MpbvpSolution& guess, double tolerance) {
  CollocationOptions options;
  options.residual_tolerance = tolerance;
  options.newton.max_iterations = 40;
  const CollocationResult r = solve_collocation(problem, guess, options);
  count(r.summary.rhs_evaluations, r.summary.jacobian_evaluations);
  return {r.summary.status, r.summary.message, r.solution, r.summary.newton_iterations};
}

struct Reached {
  CorrectorResult result;
  std::string strategy;
  int steps = 0;
  std::shared_ptr<IndirectMpbvp> bvp;
};

// The optimum of `c`: collocation from the cold start, else continuation
// from the vacuum problem (aerodynamic forces scaled by s).
Reached reach_optimum(const Configuration& c, const vls::AscentOptions& problem_options,
                      const SolveOptions& o) {
  Reached out;
  out.bvp = std::make_shared<IndirectMpbvp>(vls::make_problem(c, problem_options));
  const MpbvpSolution guess = cold_guess(*out.bvp, c, o.guess_nodes);
  out.result = collocate(*out.bvp, guess, o.residual_tolerance);
  out.strategy = "collocation from the cold-start guess";
  say(o, "cold start: " + to_string(out.result.status) + " (" + out.result.message + ")");
  if (out.result.status == Status::kConverged) return out;

  say(o, "continuation from the vacuum problem (aerodynamic forces scaled by s)");
  const MpbvpFamily family = [&](double s) {
    Configuration cs = c;
    cs.aero_scale = s * c.aero_scale;
    return std::make_shared<IndirectMpbvp>(vls::make_problem(cs, problem_options));
  };
  ContinuationOptions co;
  co.initial_step = 0.25;
  co.progress = [&](const ContinuationProgress& p) {
    say(o, fmt("  s = %.6f  step %.2e  ", p.s, p.step) + (p.accepted ? "accepted" : "rejected") +
               fmt("  (%g Newton iterations)", p.iterations));
    return true;
  };
  const Corrector corrector = [&](const Mpbvp& p, const MpbvpSolution& g) {
    return collocate(p, g, kExploreTolerance);
  };
  Configuration vacuum = c;
  vacuum.aero_scale = 0.0;
  IndirectMpbvp vacuum_bvp(vls::make_problem(vacuum, problem_options));
  const ContinuationResult cr =
      continue_solution(family, corrector, cold_guess(vacuum_bvp, c, o.guess_nodes), 0.0, 1.0, co);
  out.steps = cr.summary.accepted_steps + cr.summary.rejected_steps;
  out.result = {cr.summary.status, cr.summary.message, cr.solution, cr.summary.corrector_iterations};
  out.strategy = "continuation in the aerodynamic forces from the vacuum problem";
  if (out.result.status != Status::kConverged) return out;
  // Refine the continuation's end point to the requested tolerance.
  const int explored = out.result.iterations;
  out.result = collocate(*out.bvp, out.result.solution, o.residual_tolerance);
  out.result.iterations += explored;
  return out;
}

double last_stage_propellant_used(const OcpTrajectory& tr) {
  const auto& last = tr.phases.back();
  return last.x(4, 0) - last.x(4, last.x.cols() - 1);
}

Verification verify(const Configuration& c, const IndirectMpbvp& bvp, const MpbvpSolution& s,
                    const OcpTrajectory& tr) {
  Verification v;
  std::vector<Eigen::VectorXd> ya, yb;
  for (const auto& p : s.phases) {
    ya.push_back(p.y.col(0));
    yb.push_back(p.y.col(p.y.cols() - 1));
  }
  Eigen::VectorXd g;
  std::string error;
  v.boundary_residual_max = bvp.boundary(ya, yb, s.parameters, g, nullptr, &error)
                                ? g.cwiseAbs().maxCoeff()
                                : INFINITY;
  v.hamiltonian_max_abs = tr.max_abs_hamiltonian;
  v.min_hamiltonian_curvature = tr.min_hamiltonian_curvature;
  const ResimulationError re = resimulate(c, bvp.problem(), tr);
  v.resimulation_error_r_m = re.r_m;
  v.resimulation_error_u_mps = re.u_mps;
  v.resimulation_error_v_mps = re.v_mps;
  v.last_stage_propellant_used_kg = last_stage_propellant_used(tr);
  v.last_stage_propellant_kg = c.stages.back().propellant_kg;
  v.max_dynamic_pressure_pa = max_dynamic_pressure(c, tr);
  std::ostringstream f;
  if (!tr.ok) f << "trajectory: " << tr.error << "; ";
  if (!re.ok) f << "re-simulation failed: " << re.message << "; ";
  if (!(v.boundary_residual_max <= 1e-8)) f << fmt("boundary residual %.2e > 1e-8; ", v.boundary_residual_max);
  if (!(v.hamiltonian_max_abs <= 1e-6)) f << fmt("max |H| %.2e > 1e-6; ", v.hamiltonian_max_abs);
  if (!(v.min_hamiltonian_curvature > 0)) f << "H_bb not positive everywhere; ";
  if (!(std::abs(re.r_m) <= 100.0)) f << fmt("re-simulated radius misses by %.1f m; ", re.r_m);
  if (!(std::abs(re.u_mps) <= 0.1 && std::abs(re.v_mps) <= 0.1))
    f << fmt("re-simulated velocity misses by (%.3f, %.3f) m/s; ", re.u_mps, re.v_mps);
  v.failures = f.str();
  v.passed = v.failures.empty();
  return v;
}

// Last-stage propellant the minimum-propellant ascent of `c` needs, or
// NaN when that ascent could not be computed.
double propellant_needed(const Reached& r) {
  if (r.result.status != Status::kConverged) return NAN;
  return last_stage_propellant_used(r.bvp->trajectory(r.result.solution));
}

// The vehicle with its last stage's mass flow scaled from a quarter (at
// the same thrust: a much higher exhaust velocity, as in the thesis' own
// setting) at s = 0 to the real flow at s = 1.
Configuration with_last_flow(const Configuration& c, double s) {
  Configuration out = c;
  out.stages.back().mass_flow_kgps = c.stages.back().mass_flow_kgps * (0.25 + 0.75 * s);
  return out;
}

DirectResult solve_direct_ascent(const Configuration& c, const SolveOptions& o, const OcpProblem& ocp);

// The closest reachable final state: the minimum-violation form of the
// problem (the orbit-insertion conditions on r, u, v move into the cost as
// a least-squares penalty in their scaled units, libopt/relaxation.h),
// solved by direct transcription, which enforces every stage's propellant
// bound. The objective keeps a small weight so that the closest point's
// control is unique; it moves the closest point by far less than the miss.
constexpr double kMissObjectiveWeight = 1e-4;

void closest_reachable_state(const Configuration& c, const SolveOptions& o, Reachability& reach) {
  const OcpProblem ocp = vls::make_problem(c, o.problem);
  const OcpProblem relaxed = relax_event_constraints(ocp, ocp.num_events() - 1, {}, kMissObjectiveWeight);
  const DirectResult d = solve_direct_ascent(c, o, relaxed);
  reach.closest_status = d.status;
  reach.closest_message = d.summary.message;
  if (d.status != Status::kConverged) return;
  const Eigen::MatrixXd& x = d.phases.back().x;
  const Eigen::Index j = x.cols() - 1;
  reach.closest_converged = true;
  reach.closest_time_s = d.event_times(d.event_times.size() - 1);
  reach.closest_r_m = x(0, j);
  reach.closest_u_mps = x(2, j);
  reach.closest_v_mps = x(3, j);
  reach.closest_mass_kg = x(4, j);
  reach.miss_r_m = x(0, j) - c.mission.target_radius_m;
  reach.miss_u_mps = x(2, j);
  reach.miss_v_mps = x(3, j) - std::sqrt(c.environment.mu / c.mission.target_radius_m);
}

DirectResult solve_direct_ascent(const Configuration& c, const SolveOptions& o, const OcpProblem& ocp) {
  const std::vector<StateGuess> guess = vls::initial_state_guess(c, ocp, o.guess_nodes);
  DirectOptions d;
  d.nodes = 21;
  if (o.problem.max_dynamic_pressure_pa > 0) {
    // With a dynamic-pressure cap the optimum has a state-constrained arc
    // whose corners the error estimate resolves only slowly: refinement
    // would run on to the node limit for minutes. Solve on a fixed, finer
    // mesh instead; the re-simulation of the control judges the accuracy.
    d.nodes = 41;
    d.mesh_refinement = false;
  }
  const DirectResult r = solve_direct(ocp, &guess, d);
  count(r.summary.constraint_evaluations, r.summary.jacobian_evaluations, r.summary.hessian_evaluations);
  say(o, "direct transcription: " + r.summary.brief_report());
  return r;
}

// --method direct: Ipopt alone, verified by re-simulation.
// --method direct+indirect: Ipopt, then collocation from its costate
// estimates to the exact indirect solution, verified as the indirect path.
AscentResult solve_with_direct(const Configuration& c, const SolveOptions& o,
                               std::chrono::steady_clock::time_point start) {
  AscentResult result;
  result.config = c;
  result.reachability.budget = vls::delta_v_budget(c);
  result.reachability.propellant_available_kg = c.stages.back().propellant_kg;
  auto bvp = std::make_shared<IndirectMpbvp>(vls::make_problem(c, o.problem));
  const DirectResult d = solve_direct_ascent(c, o, bvp->problem());
  result.iterations = d.summary.iterations;
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (d.status != Status::kConverged) {
    result.status = d.status;
    result.message = "direct transcription: " + d.summary.message;
    result.strategy = "direct transcription (Ipopt)";
    result.wall_time_s = elapsed();
    return result;
  }
  if (o.method == "direct") {
    result.strategy = "direct transcription (Ipopt, Hermite-Simpson)";
    result.trajectory = to_trajectory(d);
    Verification& v = result.verification;
    const ResimulationError re = resimulate(c, bvp->problem(), result.trajectory);
    v.boundary_residual_max = d.summary.constraint_violation;
    v.hamiltonian_max_abs = NAN;
    v.min_hamiltonian_curvature = NAN;
    v.resimulation_error_r_m = re.r_m;
    v.resimulation_error_u_mps = re.u_mps;
    v.resimulation_error_v_mps = re.v_mps;
    v.last_stage_propellant_used_kg = last_stage_propellant_used(result.trajectory);
    v.last_stage_propellant_kg = c.stages.back().propellant_kg;
    v.max_dynamic_pressure_pa = max_dynamic_pressure(c, result.trajectory);
    v.passed = re.ok && std::abs(re.r_m) <= 100.0 && std::abs(re.u_mps) <= 0.1 && std::abs(re.v_mps) <= 0.1 &&
               v.last_stage_propellant_used_kg <= v.last_stage_propellant_kg;
    v.failures = v.passed ? "" : fmt("re-simulated arrival misses by (%.1f m, %.3f m/s, %.3f m/s)", re.r_m, re.u_mps, re.v_mps);
    result.status = v.passed ? Status::kConverged : Status::kUnverified;
    result.message = v.passed ? "converged (direct) and verified by re-simulation" : "not verified: " + v.failures;
    result.wall_time_s = elapsed();
    return result;
  }
  result.strategy = "direct transcription (Ipopt), then collocation from its costate estimates";
  const CorrectorResult r = collocate(*bvp, to_indirect_guess(*bvp, d), o.residual_tolerance);
  say(o, "collocation from the direct solution: " + to_string(r.status));
  result.iterations += r.iterations;
  result.solution = r.solution;
  if (r.status != Status::kConverged) {
    result.status = r.status;
    result.message = "collocation from the direct solution: " + r.message;
    result.wall_time_s = elapsed();
    return result;
  }
  result.trajectory = bvp->trajectory(r.solution);
  result.verification = verify(c, *bvp, r.solution, result.trajectory);
  result.status = result.verification.passed ? Status::kConverged : Status::kUnverified;
  result.message = result.verification.passed ? "converged and verified" : "not verified: " + result.verification.failures;
  result.wall_time_s = elapsed();
  return result;
}

AscentResult solve_counted(const Configuration& config, const SolveOptions& o);

}  // namespace

AscentResult solve_ascent(const Configuration& config, const SolveOptions& o) {
  // Counts of this call only, also when a solve throws (invalid input).
  struct Counting {
    Evaluations counted;
    Counting() { evaluations = &counted; }
    ~Counting() { evaluations = nullptr; }
  } counting;
  AscentResult result = solve_counted(config, o);
  result.evaluations = counting.counted;
  return result;
}

namespace {

AscentResult solve_counted(const Configuration& config, const SolveOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  vls::validate(config);
  if (o.method == "direct" || o.method == "direct+indirect") return solve_with_direct(config, o, start);
  AscentResult result;
  result.config = config;
  Reachability& reach = result.reachability;
  reach.budget = vls::delta_v_budget(config);
  reach.propellant_available_kg = config.stages.back().propellant_kg;
  say(o, fmt("delta-v budget: ideal %.0f m/s, needed before losses %.0f m/s", reach.budget.ideal_mps,
             reach.budget.required_mps));

  Reached reached = reach_optimum(config, o.problem, o);
  result.strategy = reached.strategy;
  result.continuation_steps = reached.steps;
  result.iterations = reached.result.iterations;
  double needed = propellant_needed(reached);

  if (reached.result.status != Status::kConverged) {
    // Walk the last stage's mass flow in from the relaxed vehicle and watch
    // the propellant the optimum burns: where it exceeds what the stage
    // has, the vehicle stops reaching the target.
    say(o, "no optimum for the vehicle as given; continuation in the last stage's mass flow");
    Reached relaxed = reach_optimum(with_last_flow(config, 0.0), o.problem, o);
    if (relaxed.result.status == Status::kConverged) {
      double s_prev = 0.0, used_prev = propellant_needed(relaxed), s_cross = NAN, used_cross = NAN;
      const MpbvpFamily family = [&](double s) {
        return std::make_shared<IndirectMpbvp>(vls::make_problem(with_last_flow(config, s), o.problem));
      };
      ContinuationOptions co;
      co.initial_step = 0.1;
      co.min_step = 1e-4;
      co.progress = [&](const ContinuationProgress& p) {
        if (!p.accepted) return true;
        IndirectMpbvp bvp(vls::make_problem(with_last_flow(config, p.s), o.problem));
        const double used = last_stage_propellant_used(bvp.trajectory(*p.solution));
        say(o, fmt("  last-stage flow %.3f kg/s: the optimum burns %.1f kg",
                   with_last_flow(config, p.s).stages.back().mass_flow_kgps, used));
        if (used > reach.propellant_available_kg && p.s > 0.0) {
          s_cross = p.s;
          used_cross = used;
          return false;  // past the feasibility boundary: enough evidence
        }
        s_prev = p.s;
        used_prev = used;
        return true;
      };
      const ContinuationResult cr = continue_solution(
          family, [&](const Mpbvp& p, const MpbvpSolution& g) { return collocate(p, g, kExploreTolerance); },
          relaxed.result.solution, 0.0, 1.0, co);
      result.continuation_steps += cr.summary.accepted_steps + cr.summary.rejected_steps;
      const double k_target = config.stages.back().mass_flow_kgps;
      if (!std::isnan(s_cross)) {
        // Interpolate the flow at which the optimum burns exactly the load.
        const double w = (reach.propellant_available_kg - used_prev) / (used_cross - used_prev);
        const double k_boundary = with_last_flow(config, s_prev + w * (s_cross - s_prev)).stages.back().mass_flow_kgps;
        reach.unreachable = true;
        reach.propellant_needed_kg = used_cross;
        reach.evidence =
            fmt("the minimum-propellant ascent burns more last-stage propellant than the %.0f kg loaded "
                "once the last stage's mass flow exceeds about %.2f kg/s ", reach.propellant_available_kg, k_boundary) +
            fmt("(continuation in the flow from %.2f kg/s; at %.2f kg/s it already burns %.0f kg); ",
                with_last_flow(config, 0).stages.back().mass_flow_kgps,
                with_last_flow(config, s_cross).stages.back().mass_flow_kgps, used_cross) +
            fmt("the vehicle's flow is %.2f kg/s.", k_target);
      } else if (cr.summary.status == Status::kStepUnderflow) {
        reach.unreachable = true;
        reach.evidence = fmt("continuation in the last stage's mass flow found no solution beyond %.3f kg/s (step underflow); ",
                             with_last_flow(config, cr.summary.s_reached).stages.back().mass_flow_kgps) +
                         fmt("the vehicle's flow is %.2f kg/s.", k_target);
      }
    }
  } else if (needed > reach.propellant_available_kg * (1.0 + 1e-9)) {
    reach.unreachable = true;
    reach.propellant_needed_kg = needed;
    reach.evidence = fmt("the minimum-propellant ascent burns %.1f kg of the last stage, which has %.1f kg.",
                         needed, reach.propellant_available_kg);
  }

  if (reach.unreachable) {
    closest_reachable_state(config, o, reach);
    result.status = Status::kUnreachable;
    result.message = "target orbit unreachable: " + reach.evidence +
                     fmt(" Ideal delta-v %.0f m/s vs %.0f m/s needed before losses.", reach.budget.ideal_mps,
                         reach.budget.required_mps);
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  if (reached.result.status != Status::kConverged) {
    result.status = reached.result.status;
    result.message = reached.result.message;
    result.solution = reached.result.solution;
    result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  MpbvpSolution solution = reached.result.solution;
  if (o.method == "shooting") {
    ShootingOptions so;
    so.segments_per_phase = o.shooting_segments;
    so.threads = o.threads;
    const ShootingResult sr = solve_shooting(*reached.bvp, solution, so);
    count(sr.summary.rhs_evaluations, sr.summary.jacobian_evaluations);
    say(o, sr.summary.brief_report());
    result.iterations += sr.summary.iterations;
    result.strategy += ", then multiple shooting from the collocation solution";
    if (sr.summary.status != Status::kConverged) {
      result.status = sr.summary.status;
      result.message = "multiple shooting: " + sr.summary.message;
      result.solution = sr.solution;
      result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return result;
    }
    solution = sr.solution;
  }
  result.solution = solution;
  result.trajectory = reached.bvp->trajectory(solution);
  result.verification = verify(config, *reached.bvp, solution, result.trajectory);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cap = o.problem.max_dynamic_pressure_pa;
  if (cap > 0 && result.verification.max_dynamic_pressure_pa > cap) {
    // q <= q_max is a state constraint; the indirect path here has no
    // junction conditions for constrained arcs, so it cannot enforce it.
    result.status = Status::kUnverified;
    result.message = fmt("the optimum peaks at a dynamic pressure of %.0f Pa, above the cap of %.0f Pa: ",
                         result.verification.max_dynamic_pressure_pa, cap) +
                     "the indirect methods cannot enforce a dynamic-pressure cap (a state path "
                     "constraint); the direct method can";
  } else if (result.verification.passed) {
    result.status = Status::kConverged;
    result.message = cap > 0 ? fmt("converged and verified; the dynamic-pressure cap of %.0f Pa is inactive", cap)
                             : std::string("converged and verified");
  } else {
    result.status = Status::kUnverified;
    result.message = "converged but not verified: " + result.verification.failures;
  }
  return result;
}

}  // namespace

}  // namespace vls_ascent
