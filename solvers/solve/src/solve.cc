// The one-call strategy (see libopt/solve.h).
#include "libopt/solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "indirect_steps.h"
#include "ipopt_lock.h"
#include "libopt/arc_structure.h"
#include "libopt/control_rate.h"
#include "libopt/indirect.h"
#include "libopt/parameter_analysis.h"
#if LIBOPT_SOLVE_HAS_DIRECT && LIBOPT_SOLVE_HAS_INDIRECT
#include "libopt/multi_arc_solve.h"
#endif

namespace libopt {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One solve's bookkeeping: the steps taken, progress and cancellation.
class Run {
 public:
  Run(const SolveOptions& options, SolveResult* result) : options_(options), result_(result) {}
  // Reports a line; false when the caller cancelled.
  bool say(const std::string& step, const std::string& message) {
    log_if(options_.log, LogLevel::kInfo, step + ": " + message);
    if (options_.progress && !options_.progress({step, message})) cancelled_ = true;
    return !cancelled_;
  }
  bool cancelled() const { return cancelled_; }
  void add(SolveStep step) {
    say(step.method, to_string(step.status) + (step.message.empty() ? "" : " (" + step.message + ")"));
    result_->steps.push_back(std::move(step));
  }
  const SolveOptions& options() const { return options_; }

 private:
  const SolveOptions& options_;
  SolveResult* result_;
  bool cancelled_ = false;
};

#if LIBOPT_SOLVE_HAS_DIRECT
struct DirectOutcome {
  DirectResult result;
  OcpTrajectory trajectory;
};

DirectOutcome run_direct(const OcpProblem& stated, const Guess& guess, Run& run, const std::string& label,
                         const DirectOptions* options = nullptr) {
  const auto t0 = Clock::now();
  DirectOutcome out;
  // Free parameters (and free times) start from the guess's values.
  const OcpProblem problem = guess.apply_to(stated);
  const std::vector<StateGuess> states = with_fitted_controls(problem, guess).state_guesses();
  DirectOptions o = options ? *options : run.options().direct;
  if (!o.log) o.log = run.options().log;
  {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    out.result = solve_direct(problem, &states, o);
  }
  const DirectSummary& s = out.result.summary;
  if (!out.result.phases.empty()) {
    out.trajectory = to_trajectory(out.result);
    out.trajectory.nu = out.result.nu_physical;
    out.trajectory.parameters = problem.parameters();
    const std::vector<int> free = problem.free_parameters();
    for (size_t j = 0; j < free.size(); ++j)
      out.trajectory.parameters(free[j]) = out.result.free_parameters(static_cast<Eigen::Index>(j));
    evaluate_along(problem, &out.trajectory);
  }
  SolveStep step{label, s.status, s.message, s.iterations, s.constraint_evaluations, s.jacobian_evaluations,
                 s.hessian_evaluations, seconds_since(t0), s.evaluation_time_s, s.ipopt_time_s, s.mesh_time_s};
  run.add(step);
  return out;
}

// Direct at the homotopy parameter's start, then continuation along it to
// the stated value, each step warm-started from the last solution.
std::optional<DirectOutcome> direct_homotopy(const OcpProblem& problem, const Guess& guess, Run& run) {
  const int h = problem.homotopy_parameter();
  const double target = problem.parameter(h).value, start = problem.parameter(h).homotopy_start;
  auto at = [&](double s) {
    OcpProblem p = problem;
    p.set_parameter_value(h, start + s * (target - start));
    return p;
  };
  if (!run.say("homotopy", "direct at " + problem.parameter_name(h) + " = " + std::to_string(start) +
                               ", then continuation to " + std::to_string(target)))
    return std::nullopt;
  DirectOutcome last = run_direct(at(0.0), guess, run, "direct (homotopy start)");
  if (last.result.status != Status::kConverged) return std::nullopt;
  double s = 0.0, step = 0.25;
  for (int i = 0; i < run.options().max_homotopy_steps && s < 1.0 && !run.cancelled(); ++i) {
    const double next = std::min(1.0, s + step);
    const OcpProblem p = at(next);
    DirectOutcome trial =
        run_direct(p, to_guess(p, last.trajectory), run, "direct (homotopy s = " + std::to_string(next) + ")");
    if (trial.result.status == Status::kConverged) {
      s = next;
      last = std::move(trial);
      step = std::min(1.0, 2.0 * step);
    } else {
      step *= 0.5;
      if (step < 1e-3) return std::nullopt;
    }
  }
  if (s < 1.0) return std::nullopt;
  return last;
}
#endif

// The statement features the indirect path does not enforce, or "": it
// solves without them, and verify() then checks the solution against them
// (an inactive bound or path constraint leaves the optimum unchanged).
std::string indirect_unenforced(const OcpProblem& problem) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  for (int k = 0; k < problem.num_phases(); ++k) {
    const PhaseOptions& o = problem.phase_options(k);
    const std::string where = "phase " + std::to_string(k) + (o.name.empty() ? "" : " (" + o.name + ")");
    if (problem.phase(k).num_path_constraints() > 0) add(where + " has path constraints");
    if (o.state_lower.size() || o.state_upper.size()) {
      const int n = problem.num_states(k);
      bool bounded = false;
      for (int i = 0; i < n; ++i)
        bounded = bounded || (o.state_lower.size() && std::isfinite(o.state_lower(i))) ||
                  (o.state_upper.size() && std::isfinite(o.state_upper(i)));
      if (bounded) add(where + " has state bounds");
    }
  }
  for (int i : problem.free_parameters())
    if (std::isfinite(problem.parameter(i).lower) || std::isfinite(problem.parameter(i).upper))
      add("free parameter " + problem.parameter_name(i) + " has bounds");
  return out;
}

void finish(const OcpProblem& problem, SolveResult* r, Clock::time_point start) {
  r->wall_time_s = seconds_since(start);
  const std::vector<int> free = problem.free_parameters();
  r->free_parameters.resize(static_cast<Eigen::Index>(free.size()));
  for (size_t i = 0; i < free.size(); ++i)
    r->free_parameters(static_cast<Eigen::Index>(i)) =
        r->trajectory.parameters.size() == problem.num_parameters() ? r->trajectory.parameters(free[i])
                                                                    : problem.parameter(free[i]).value;
}

// How bad the worst failed check is: a solution that misses a constraint
// (events, path, bounds) is worse than one that is feasible but not
// accurate enough (re-simulation), which is worse than one failing only an
// optimality check (Hamiltonian, Legendre–Clebsch).
int severity(const Verification& v) {
  if (v.passed) return 0;
  int worst = 0;
  for (const VerificationCheck& c : v.checks) {
    if (c.passed) continue;
    int s = 1;
    if (c.name == "resimulation" || c.name == "resimulated_path_constraints") s = 2;
    if (c.name == "event_residual" || c.name == "path_constraints" || c.name == "bounds" ||
        c.name == "parameter_bounds")
      s = 3;
    if (c.name == "trajectory") s = 4;
    worst = std::max(worst, s);
  }
  return worst;
}

// Takes a candidate: verifies it and makes it the result if it is the first
// verified one, the first candidate at all, or less severely wrong than the
// unverified one held so far.
bool accept(const OcpProblem& problem, const std::string& method, OcpTrajectory trajectory, double objective,
            const VerifyTolerances& tol, Run& run, SolveResult* r, bool* have) {
  const auto t0 = Clock::now();
  Verification v = verify(problem, trajectory, tol);
  SolveStep step{"verify (" + method + ")", v.passed ? Status::kConverged : Status::kUnverified,
                 v.passed ? "every check passed" : v.failures(), 0, 0, 0, 0, seconds_since(t0)};
  run.add(step);
  if (v.passed || !*have || severity(v) < severity(r->verification)) {
    r->method = method;
    r->trajectory = std::move(trajectory);
    r->objective = objective;
    r->verification = std::move(v);
    r->verified = r->verification.passed;
    *have = true;
  }
  return r->verified;
}


// The candidates of one solve: the first verified one wins, else the first.
struct Attempts {
  const OcpProblem& problem;
  Run& run;
  SolveResult* result;
  bool have = false;
  std::vector<int> held;  // of the indirect candidate last offered
  Status last_status = Status::kSolverFailure;
  std::string last_message;
  // The control structure the direct solution shows (bang, singular,
  // interior arcs; ringing), when it is more than one interior arc.
  std::vector<Arc> arcs;
  std::string structure;
  void note(Status s, const std::string& m) {
    last_status = s;
    last_message = m;
  }
  // Verifies a candidate; true when it is verified (the strategy is done).
  bool offer(const std::string& method, OcpTrajectory trajectory, double objective) {
    const bool ok = accept(problem, method, std::move(trajectory), objective, run.options().verify, run, result, &have);
    if (result->method == method) result->held_parameters = method == "direct" ? std::vector<int>{} : held;
    return ok;
  }
};

#if LIBOPT_SOLVE_HAS_DIRECT && LIBOPT_SOLVE_HAS_INDIRECT
// kAuto on a bang–bang or bang–singular–bang structure (every arc of a
// planned phase on a bound or singular): the multi-arc formulation solved
// from the direct solution (libopt/multi_arc_solve.h). Its verified
// indirect answer is returned merged into the stated phases, with the
// verification of the expanded problem (one phase per arc: the control
// is smooth on each, and H_uu = 0 on a singular arc is checked by Kelley's
// condition instead of Legendre–Clebsch). True when it verified.
bool multi_arc(const OcpProblem& stated, const DirectOutcome& d, Attempts& a) {
  Run& run = a.run;
  if (a.arcs.empty() || !stated.free_parameters().empty()) return false;
  std::vector<ArcPlan> plans = arc_plans(a.arcs, stated);
  if (plans.empty()) return false;
  for (const ArcPlan& plan : plans)
    for (ArcKind k : plan.kinds)
      if (k == ArcKind::kInterior) return false;  // saturation of a regular control: the plain handoff
  // The detected plans, then (when they do not verify) the same with the
  // short singular arcs between opposite bounds read as switches.
  const std::vector<ArcPlan> alternative = bang_bang_plans(plans);
  MultiArcResult m;
  bool verified = false;
  for (const std::vector<ArcPlan>* candidate : std::vector<const std::vector<ArcPlan>*>{&plans, &alternative}) {
    if (candidate->empty() || run.cancelled()) continue;
    std::string arcs;
    for (ArcKind k : candidate->front().kinds) arcs += (arcs.empty() ? "" : " - ") + arc_label(k);
    if (!run.say("multi-arc", "solving on the structure " + arcs)) return false;
    m = solve_multi_arc(stated, *candidate, to_guess(stated, d.trajectory), run.options());
    for (const SolveStep& step : m.steps) run.add(step);
    if (!m.direct.remarks.empty()) run.say("multi-arc", "direct on the structure: " + m.direct.remarks);
    if (!m.indirect.solved || !m.formulation) {
      a.note(m.indirect.step.status, "multi-arc: " + m.message);
      continue;
    }
    const Verification& v = m.indirect.verification;
    run.add({"verify (multi-arc)", v.passed ? Status::kConverged : Status::kUnverified,
             v.passed ? "every check passed" : v.failures(), 0, 0, 0, 0, 0.0});
    if (v.passed) {
      verified = true;
      break;
    }
    a.note(Status::kUnverified, "multi-arc: " + m.message);
  }
  if (!verified) return false;
  const Verification& v = m.indirect.verification;
  SolveResult* r = a.result;
  r->method = "multi-arc " + std::string(run.options().method == SolveMethod::kShooting ? "shooting" : "collocation");
  r->trajectory = m.formulation->merge(m.indirect.trajectory);
  r->objective = m.indirect.objective;
  r->verification = v;
  r->verified = true;
  a.have = true;
  a.arcs = m.indirect.arcs;
  a.structure = "solved on the structure " + m.formulation->describe(m.indirect.trajectory) + " (multi-arc)";
  return true;
}
#endif

#if LIBOPT_SOLVE_HAS_DIRECT
// Σ over the rated phases of weight ∫ w² dt on a direct trajectory of the
// rate form (nodes and midpoints alternating): the part of its objective
// the statement does not have, by the transcription's own Simpson rule.
double rate_penalty(const std::vector<int>& control, double weight, const OcpTrajectory& t) {
  double total = 0.0;
  for (size_t k = 0; k < control.size() && k < t.phases.size(); ++k) {
    if (control[k] < 0) continue;
    const PhaseTrajectory& p = t.phases[k];
    for (Eigen::Index j = 0; j + 2 < p.t.size(); j += 2) {
      const double w0 = p.u(control[k], j), wm = p.u(control[k], j + 1), w1 = p.u(control[k], j + 2);
      total += weight * (p.t(j + 2) - p.t(j)) / 6.0 * (w0 * w0 + 4.0 * wm * wm + w1 * w1);
    }
  }
  return total;
}

// Ipopt's largest barrier parameter for a solve that starts from a
// solution of a neighbouring problem (DirectOptions::max_barrier_parameter).
constexpr double kNearSolutionBarrier = 1e-3;

// SolveOptions::control_rate_weights: the control-rate form of the
// path-constrained phases, from the unverified direct optimum d. True when
// one of its solves verified (then offered as the answer).
bool control_rate_form(const OcpProblem& stated, const DirectOutcome& d, const ArcStructure* structure, Attempts& a) {
  Run& run = a.run;
  const std::vector<double>& weights = run.options().control_rate_weights;
  if (weights.empty() || d.trajectory.phases.empty() || run.cancelled()) return false;
  std::vector<int> control(stated.num_phases(), -1);
  std::string rated;
  for (int k = 0; k < stated.num_phases(); ++k) {
    if (stated.phase(k).num_path_constraints() == 0 || stated.num_controls(k) == 0) continue;
    control[k] = 0;
    if (structure)
      for (const ControlArcs& c : structure->controls)
        if (c.phase == k && c.ringing) {
          control[k] = c.control;
          break;
        }
    rated += (rated.empty() ? "" : ", ") + std::string("phase ") + std::to_string(k) + " " + stated.control_name(k, control[k]);
  }
  if (rated.empty()) return false;
  if (!run.say("control-rate form", "the direct optimum is not verified; its path-constrained phases' controls (" +
                                        rated + ") become states driven by their rates"))
    return false;
  Guess guess = to_control_rate_guess(stated, control, to_guess(stated, d.trajectory));
  DirectOptions o = run.options().direct;
  o.mesh_refinement = true;
  // Each solve starts next to a solution (of the stated problem, then of
  // the last weight): a small barrier keeps it there. With Ipopt's own
  // bound the first steps of the VLS ascent's rate form under a q cap can
  // leave for a distant local optimum or wander to the iteration limit,
  // depending on rounding; capped at kNearSolutionBarrier it verified at
  // every cap tried, 35 to 55 kPa (docs/vls-ascent.md).
  if (!(o.max_barrier_parameter > 0)) o.max_barrier_parameter = kNearSolutionBarrier;
  bool verified = false;
  for (double w : weights) {
    if (run.cancelled()) break;
    const OcpProblem rate_form = with_control_rates(stated, control, w);
    char label[96];
    std::snprintf(label, sizeof label, "direct (control-rate form, weight %.3g)", w);
    const DirectOutcome r = run_direct(rate_form, guess, run, label, &o);
    if (r.result.status != Status::kConverged) break;
    guess = to_guess(rate_form, r.trajectory);
    OcpTrajectory back = from_control_rates(stated, control, r.trajectory);
    evaluate_along(stated, &back);
    const double objective = r.result.summary.objective - rate_penalty(control, w, r.trajectory);
    if (!a.offer("direct (control-rate form)", std::move(back), objective)) break;
    verified = true;
  }
  return verified;
}
#endif

void run_strategy(const OcpProblem& stated, const Guess& guess, Attempts& a) {
  Run& run = a.run;
  const SolveMethod method = run.options().method;
#if LIBOPT_SOLVE_HAS_INDIRECT
  std::unique_ptr<IndirectMpbvp> bvp;
  try {
    bvp = std::make_unique<IndirectMpbvp>(stated);
  } catch (const std::invalid_argument& e) {
    // The statement has no indirect form (e.g. more event constraints than
    // states): the direct path alone can solve it.
    a.note(Status::kInvalidInput, std::string("indirect path: ") + e.what());
    run.say("indirect", e.what());
    if (method == SolveMethod::kCollocation || method == SolveMethod::kShooting) return;
  }
  // Indirect from the guess itself (kCollocation, kShooting; kAuto when the
  // guess carries costates).
  const bool from_guess = method == SolveMethod::kCollocation || method == SolveMethod::kShooting ||
                          (method == SolveMethod::kAuto && guess.has_costates());
  if (from_guess && bvp) {
    // Free parameters the guess has at a bound are held there.
    const std::vector<HeldParameter> held = parameters_at_bounds(stated);
    const IndirectMpbvp* use = bvp.get();
    std::unique_ptr<IndirectMpbvp> held_bvp;
    const OcpProblem held_problem = hold_parameters(stated, held);
    const Guess held_guess = without_held(stated, guess, held);
    if (!held.empty()) {
      held_bvp = std::make_unique<IndirectMpbvp>(held_problem);
      use = held_bvp.get();
      run.say("indirect", describe(stated, held) + " (the guess's value)");
    }
    for (const HeldParameter& h : held) a.held.push_back(h.index);
    IndirectOutcome c = run_collocation(*use, indirect_guess(*use, held_guess), run.options(), "collocation");
    run.add(c.step);
    if (!c.converged && run.options().homotopy_fallback && stated.homotopy_parameter() >= 0 && !run.cancelled()) {
      c = run_indirect_homotopy(held_problem, held_guess, run.options(),
                                [&](const std::string& line) { return run.say("continuation", line); });
      run.add(c.step);
    }
    std::string name = "collocation";
    if (c.converged && method == SolveMethod::kShooting && !run.cancelled()) {
      c = run_shooting(*use, c.solution, run.options(), "shooting");
      run.add(c.step);
      name = "shooting";
    }
    a.note(c.step.status, name + ": " + c.step.message);
    if (c.converged && a.offer(name, indirect_trajectory(*use, c.solution), indirect_objective(*use, c.solution)))
      return;
    if (method != SolveMethod::kAuto || run.cancelled()) return;
  }
#endif
#if LIBOPT_SOLVE_HAS_DIRECT
  if (method == SolveMethod::kCollocation || method == SolveMethod::kShooting || run.cancelled()) return;
  std::optional<DirectOutcome> d = run_direct(stated, guess, run, "direct");
  // A solution whose mesh error estimate would not settle (e.g. at a
  // singular point of the dynamics) is still a close start for the handoff.
  const bool usable = d->result.status == Status::kConverged ||
                      (d->result.status == Status::kMeshLimit && !d->result.phases.empty());
  if (!usable) {
    a.note(d->result.status, "direct: " + d->result.summary.message);
    d.reset();
    if (method == SolveMethod::kAuto && run.options().homotopy_fallback && stated.homotopy_parameter() >= 0 &&
        !run.cancelled())
      d = direct_homotopy(stated, guess, run);
  }
  if (!d || run.cancelled()) return;
  a.note(d->result.status, "direct: " + d->result.summary.message);
  std::optional<ArcStructure> detected;
  try {
    const ArcStructure structure = detect_arc_structure(stated, d->trajectory);
    detected = structure;
    a.arcs = structure.arcs();
    bool plain = !structure.ringing;
    for (const Arc& arc : a.arcs) plain = plain && arc.kind == ArcKind::kInterior;
    if (!plain) {
      a.structure = structure.description;
      run.say("structure", structure.description);
    }
  } catch (const std::invalid_argument& e) {
    run.say("structure", std::string("not detected: ") + e.what());
  }
#if LIBOPT_SOLVE_HAS_INDIRECT
  if (method == SolveMethod::kAuto && multi_arc(stated, *d, a)) return;
  if (run.cancelled()) return;
  const bool handoff = method == SolveMethod::kAuto ||
                       method == SolveMethod::kDirectThenCollocation || method == SolveMethod::kDirectThenShooting;
  if (handoff && bvp) {
    const bool shooting = method == SolveMethod::kDirectThenShooting;
    const std::string name = shooting ? "shooting" : "collocation";
    // Free parameters the direct solution holds at a bound stay there.
    OcpProblem at = stated;
    const std::vector<int> free = stated.free_parameters();
    for (size_t j = 0; j < free.size(); ++j) {
      const ParameterSpec& s = stated.parameter(free[j]);
      at.set_parameter_value(free[j], std::min(std::max(d->result.free_parameters(static_cast<Eigen::Index>(j)), s.lower), s.upper));
    }
    const std::vector<HeldParameter> held = parameters_at_bounds(at);
    const IndirectMpbvp* use = bvp.get();
    std::unique_ptr<IndirectMpbvp> held_bvp;
    DirectResult direct = d->result;
    if (!held.empty()) {
      held_bvp = std::make_unique<IndirectMpbvp>(hold_parameters(at, held));
      use = held_bvp.get();
      Guess values;
      values.free_parameters = direct.free_parameters;
      direct.free_parameters = without_held(at, values, held).free_parameters;
      run.say("indirect", describe(stated, held) + " (active in the direct solution)");
    }
    a.held.clear();
    for (const HeldParameter& h : held) a.held.push_back(h.index);
    const MpbvpSolution start = to_indirect_guess(*use, direct);
    const IndirectOutcome c = shooting ? run_shooting(*use, start, run.options(), "shooting (from direct)")
                                       : run_collocation(*use, start, run.options(), "collocation (from direct)");
    run.add(c.step);
    a.note(c.step.status, name + " (from direct): " + c.step.message);
    if (c.converged && a.offer(name, indirect_trajectory(*use, c.solution), indirect_objective(*use, c.solution)))
      return;
    if (run.cancelled()) return;
  }
#endif
  if (a.offer("direct", d->trajectory, d->result.summary.objective)) return;
  control_rate_form(stated, *d, detected ? &*detected : nullptr, a);
#else
  (void)stated;
  (void)guess;
#endif
}

}  // namespace

SolveResult solve(const OcpProblem& problem, const SolveOptions& options, const Guess* user_guess) {
  const auto start = Clock::now();
  SolveResult r;
  Run run(options, &r);
  auto fail = [&](Status status, const std::string& message) {
    r.status = status;
    r.message = message;
    finish(problem, &r, start);
    return r;
  };
  std::string why;
  if (!options.validate(&why)) return fail(Status::kInvalidInput, "invalid options: " + why);
  why = problem.validate();
  if (!why.empty()) return fail(Status::kInvalidInput, "invalid problem: " + why);
  if (user_guess) {
    why = user_guess->validate(problem);
    if (!why.empty()) return fail(Status::kInvalidInput, "invalid guess: " + why);
  }
  const SolveMethod method = options.method;
  const bool wants_direct = method == SolveMethod::kDirect || method == SolveMethod::kDirectThenCollocation ||
                            method == SolveMethod::kDirectThenShooting;
  const bool wants_indirect = method != SolveMethod::kDirect && method != SolveMethod::kAuto;
  (void)wants_direct;
#if !LIBOPT_SOLVE_HAS_DIRECT
  if (wants_direct) return fail(Status::kInvalidInput, "the direct back-end (libopt::direct) is not built");
#endif
#if !LIBOPT_SOLVE_HAS_INDIRECT
  if (wants_indirect) return fail(Status::kInvalidInput, "the indirect back-ends (collocation, shooting) are not built");
#endif
  const std::string unenforced = indirect_unenforced(problem);
  if (wants_indirect && !unenforced.empty())
    run.say("indirect", "not enforced on the indirect path, checked by verification: " + unenforced);
  const OcpProblem stated = user_guess ? user_guess->apply_to(problem) : problem;
  Guess guess;
  try {
    guess = user_guess ? *user_guess : default_guess(stated, options.guess_points);
  } catch (const std::invalid_argument& e) {
    return fail(Status::kInvalidInput, e.what());
  }
  if (!run.say("guess", user_guess ? "the caller's guess" : "the default guess (minimum-change event states)"))
    return fail(Status::kUserAbort, "cancelled by the progress callback");

  Attempts a{problem, run, &r, false, {}, Status::kSolverFailure, {}, {}, {}};
  run_strategy(stated, guess, a);
  r.arcs = a.arcs;
  if (run.cancelled()) return fail(Status::kUserAbort, "cancelled by the progress callback");
  if (!a.have)
    return fail(a.last_status, a.last_message.empty() ? "no back-end could solve the problem" : a.last_message);
  r.status = r.verified ? Status::kConverged : Status::kUnverified;
  r.message = r.verified ? "converged and verified (" + r.method + ")"
                         : "converged (" + r.method + ") but not verified: " + r.verification.failures();
  const bool indirect_result =
      r.method == "collocation" || r.method == "shooting" || r.method.rfind("multi-arc", 0) == 0;
  if (indirect_result && !unenforced.empty())
    r.message += "; not enforced by the indirect path (" + unenforced + "), " +
                 (r.verified ? "satisfied by the solution" : "see the verification");
  if (indirect_result && !r.held_parameters.empty()) {
    std::vector<HeldParameter> held;
    for (int i : r.held_parameters) {
      const ParameterSpec& s = problem.parameter(i);
      const double v = r.trajectory.parameters(i);
      held.push_back({i, std::abs(v - s.lower) <= std::abs(v - s.upper) ? -1 : 1, v});
    }
    r.message += "; active bound: " + describe(problem, held) + (r.verified ? " (the sign of its dJ/dp verified)" : "");
  }
  if (!a.structure.empty())
    r.message += r.method.rfind("multi-arc", 0) == 0 ? "; " + a.structure
                                                     : "; control structure of the direct solution: " + a.structure;
  finish(problem, &r, start);
  return r;
}

}  // namespace libopt
