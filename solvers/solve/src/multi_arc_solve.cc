// Solves on a detected control structure (see libopt/multi_arc_solve.h).
#include "libopt/multi_arc_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include <Eigen/QR>
#include <stdexcept>

#include "indirect_steps.h"
#include "ipopt_lock.h"
#include "libopt/arc_structure.h"
#include "libopt/solvers/direct.h"

namespace libopt {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void add_arc_checks(const ArcConditions& c, const MultiArcTolerances& tol, Verification* v) {
  if (!c.ok) {
    v->checks.push_back({"switching_sign", INFINITY, tol.switching_sign, false, c.error});
  } else {
    v->checks.push_back({"switching_sign", c.bang_sign, tol.switching_sign, c.bang_sign <= tol.switching_sign,
                         "largest wrong-signed scaled switching function on a bang arc" +
                             (c.bang_where.empty() ? std::string() : ", at " + c.bang_where)});
    if (c.has_singular) {
      v->checks.push_back({"singular_switching", c.singular_residual, tol.singular_switching,
                           c.singular_residual <= tol.singular_switching,
                           "largest |scaled switching function| on a singular arc, at " + c.singular_where});
      v->checks.push_back({"kelley", c.kelley, tol.kelley, c.kelley >= tol.kelley,
                           "smallest -d/du S'' (scaled) on a singular arc (must be at least the threshold), at " +
                               c.kelley_where});
    }
  }
  v->passed = std::all_of(v->checks.begin(), v->checks.end(), [](const VerificationCheck& k) { return k.passed; });
}

namespace {

// A guess of expanded() as one of direct_problem(ε > 0): on the regularised
// arcs the control becomes the last state and its rate (finite
// differences in time) the control.
Guess regularised_guess(const MultiArcProblem& ma, const Guess& g) {
  Guess out = g;
  const OcpProblem& ex = ma.expanded();
  for (int a = 0; a < ma.num_arcs(); ++a) {
    if (ma.arc_kind(a) != ArcKind::kSingular || ma.arc_control(a) < 0) continue;
    GuessPhase& q = out.phases[a];
    const int c = ma.arc_control(a), n = static_cast<int>(q.x.rows()), M = q.num_points();
    const PhaseOptions& o = ex.phase_options(a);
    Eigen::RowVectorXd u = q.u.cols() == M ? Eigen::RowVectorXd(q.u.row(c))
                                           : Eigen::RowVectorXd::Constant(M, 0.5 * (o.control_lower(c) + o.control_upper(c)));
    u = u.cwiseMax(o.control_lower(c)).cwiseMin(o.control_upper(c));
    Eigen::VectorXd t = q.t;
    if (t.size() != M) {
      const double ta = g.event_times.size() ? g.event_times(a) : ex.event_time(a).value;
      const double tb = g.event_times.size() ? g.event_times(a + 1) : ex.event_time(a + 1).value;
      t = ta + q.tau.array() * (tb - ta);
    }
    // The guess's singular control usually rings (that is what the
    // regularisation is for): its rate would be huge and the penalty's
    // first iterates would rather collapse the arc. Start from the
    // least-squares quadratic in time instead, clamped into the bounds.
    const double t0 = t(0), span = std::max(t(M - 1) - t(0), 1e-300);
    const int degree = std::min(2, M - 1);
    Eigen::MatrixXd V(M, degree + 1);
    for (int j = 0; j < M; ++j)
      for (int k = 0; k <= degree; ++k) V(j, k) = std::pow((t(j) - t0) / span, k);
    const Eigen::VectorXd coef = V.colPivHouseholderQr().solve(u.transpose());
    Eigen::RowVectorXd w = Eigen::RowVectorXd::Zero(M);
    for (int j = 0; j < M; ++j) {
      const double s = (t(j) - t0) / span;
      double du = 0.0;
      for (int k = 1; k <= degree; ++k) du += k * coef(k) * std::pow(s, k - 1) / span;
      u(j) = std::min(o.control_upper(c), std::max(o.control_lower(c), (V.row(j) * coef)(0)));
      w(j) = du;
    }
    q.x.conservativeResize(n + 1, Eigen::NoChange);
    q.x.row(n) = u;
    if (q.u.cols() != M) q.u.setZero(ex.num_controls(a), M);
    q.u.row(c) = w;
    if (q.lambda.cols()) {
      q.lambda.conservativeResize(n + 1, Eigen::NoChange);
      q.lambda.row(n).setZero();
    }
  }
  return out;
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace

MultiArcResult solve_multi_arc(const OcpProblem& problem, const std::vector<ArcPlan>& plans, const Guess& guess,
                               const SolveOptions& options, const MultiArcOptions& multi_arc) {
  MultiArcResult r;
  std::shared_ptr<MultiArcProblem> ma;
  Guess split;
  try {
    ma = std::make_shared<MultiArcProblem>(problem, plans);
    split = ma->split(guess);
  } catch (const std::invalid_argument& e) {
    r.message = e.what();
    return r;
  }
  for (double w : multi_arc.singular_rate_weights)
    if (!(w > 0.0) || !std::isfinite(w)) {
      r.message = "multi-arc: singular_rate_weights must be positive and finite";
      return r;
    }
  r.formulation = ma;
  const OcpProblem& expanded = ma->expanded();
  bool singular = false;
  for (int a = 0; a < ma->num_arcs(); ++a) singular = singular || ma->arc_kind(a) == ArcKind::kSingular;
  // 1. Direct on the structure (regularised on singular arcs, continued
  //    down the weights).
  auto t0 = std::chrono::steady_clock::now();
  DirectOptions dopt = options.direct;
  if (!dopt.log) dopt.log = options.log;
  std::vector<double> weights{0.0};
  if (singular && !multi_arc.singular_rate_weights.empty()) weights = multi_arc.singular_rate_weights;
  const OcpProblem dp0 = ma->direct_problem();
  Guess start = split;
  DirectResult d;
  double solved_weight = -1.0;
  bool collapsed = false;
  OcpTrajectory solved;
  SolveStep& total = r.direct.step;
  total = {"direct (multi-arc)", Status::kSolverFailure, "", 0, 0, 0, 0, 0.0};
  for (size_t i = 0; i < weights.size(); ++i) {
    const auto ts = std::chrono::steady_clock::now();
    const double eps = weights[i];
    const OcpProblem dp = eps > 0.0 ? ma->direct_problem(eps) : dp0;
    const Guess g = eps > 0.0 && solved_weight < 0.0 ? regularised_guess(*ma, start) : start;
    const std::vector<StateGuess> states = g.state_guesses();
    DirectOptions o = dopt;
    if (eps > 0.0) o.mesh_tolerance = std::min(o.mesh_tolerance, multi_arc.singular_mesh_tolerance);
    {
      std::lock_guard<std::mutex> lock(ipopt_mutex());
      d = solve_direct(g.apply_to(dp), &states, o);
    }
    const DirectSummary& s = d.summary;
    SolveStep step{eps > 0.0 ? "direct (multi-arc, rate weight " + sci(eps) + ")" : "direct (multi-arc)", s.status,
                   s.message, s.iterations, s.constraint_evaluations, s.jacobian_evaluations, s.hessian_evaluations,
                   seconds_since(ts), s.evaluation_time_s, s.ipopt_time_s, s.mesh_time_s};
    r.steps.push_back(step);
    total.evaluation_time_s += step.evaluation_time_s;
    total.ipopt_time_s += step.ipopt_time_s;
    total.mesh_time_s += step.mesh_time_s;
    total.iterations += step.iterations;
    total.function_evaluations += step.function_evaluations;
    total.jacobian_evaluations += step.jacobian_evaluations;
    total.hessian_evaluations += step.hessian_evaluations;
    total.status = s.status;
    total.message = s.message;
    const bool usable = d.status == Status::kConverged || (d.status == Status::kMeshLimit && !d.phases.empty());
    if (!usable) break;  // the last solved weight stands
    solved = to_trajectory(d);
    solved.nu = d.nu_physical;
    solved.parameters = dp.parameters();
    r.direct.objective = d.summary.objective - (eps > 0.0 ? ma->rate_penalty(solved, eps) : 0.0);
    // Solved: the NLP converged on its last mesh; a mesh target not met
    // (kMeshLimit, in the step) is for verification's re-simulation to judge.
    r.direct.solved = true;
    r.direct.step.message = s.message + " (mesh error estimate " + sci(s.error_estimate) + ")";
    solved_weight = eps;
    start = to_guess(dp, solved);
    // An arc shrunk to nothing is another structure (and the next
    // weight's problem would be invalid): stop there and say so.
    for (Eigen::Index e = 1; e < d.event_times.size(); ++e)
      if (!(d.event_times(e) > d.event_times(e - 1))) collapsed = true;
    if (collapsed) {
      r.direct.solved = false;
      r.direct.remarks = "an arc shrank to zero length at rate weight " + sci(eps) +
                         " (the structure does not hold for the direct path)";
      break;
    }
  }
  total.wall_time_s = seconds_since(t0);
  Guess indirect_start = split;
  if (solved_weight >= 0.0) {
    r.direct.rate_weight = solved_weight;
    r.direct.trajectory = ma->unregularised(solved);
    evaluate_along(dp0, &r.direct.trajectory);
    r.direct.arcs = ma->arcs(r.direct.trajectory);
    r.direct.verification = verify(dp0, r.direct.trajectory, options.verify);
    if (!collapsed) indirect_start = to_guess(expanded, r.direct.trajectory);
    // Ringing of the answer's singular control (the symptom the
    // regularisation removes).
    try {
      const ArcStructure st = detect_arc_structure(expanded, r.direct.trajectory);
      for (const ControlArcs& ca : st.controls) {
        const int a = ca.phase;
        if (ma->arc_kind(a) != ArcKind::kSingular || ca.control != ma->arc_control(a) || !ca.ringing) continue;
        r.direct.ringing = true;
        r.direct.ringing_amplitude = std::max(r.direct.ringing_amplitude, ca.ringing_amplitude);
      }
    } catch (const std::invalid_argument& e) {
      // Detection needs what verification already checked; say so rather
      // than report "no ringing" unexamined.
      r.direct.remarks += std::string(r.direct.remarks.empty() ? "" : "; ") + "ringing not examined: " + e.what();
    }
    if (singular && !collapsed) {
      std::string& m = r.direct.remarks;
      if (solved_weight > 0.0)
        m += std::string(m.empty() ? "" : "; ") + "singular arcs regularised (control-rate weight continued to " +
             sci(solved_weight) + ")";
      if (r.direct.ringing)
        m += std::string(m.empty() ? "" : "; ") + "the direct singular control rings (amplitude " +
             sci(r.direct.ringing_amplitude) + ")" +
             (solved_weight > 0.0 ? "" : ": set MultiArcOptions::singular_rate_weights to regularise it");
    }
  }
  if (!multi_arc.indirect) {
    if (!r.direct.solved) r.message = "multi-arc direct: " + total.message;
    return r;
  }
  // 2. Collocation (then shooting) on the multi-arc MPBVP.
  t0 = std::chrono::steady_clock::now();
  std::unique_ptr<IndirectMpbvp> bvp;
  try {
    bvp = std::make_unique<IndirectMpbvp>(expanded, ma->indirect_options());
  } catch (const std::invalid_argument& e) {
    r.message = std::string("multi-arc indirect: ") + e.what();
    return r;
  }
  MpbvpSolution bvp_start;
  try {
    bvp_start = indirect_guess(*bvp, indirect_start);
  } catch (const std::invalid_argument& e) {
    r.message = std::string("multi-arc indirect: ") + e.what();
    return r;
  }
  IndirectOutcome c = run_collocation(*bvp, bvp_start, options, "collocation (multi-arc)");
  r.steps.push_back(c.step);
  if (c.converged && options.method == SolveMethod::kShooting) {
    const IndirectOutcome s = run_shooting(*bvp, c.solution, options, "shooting (multi-arc)");
    r.steps.push_back(s.step);
    c.converged = s.converged;
    c.solution = s.solution;
    c.step.method = s.step.method;
    c.step.status = s.step.status;
    c.step.message = s.step.message;
    c.step.iterations += s.step.iterations;
  }
  c.step.wall_time_s = seconds_since(t0);
  r.indirect.step = c.step;
  r.indirect.solved = c.converged;
  if (!c.converged) {
    r.message = "multi-arc indirect: " + c.step.message;
    return r;
  }
  r.indirect.trajectory = indirect_trajectory(*bvp, c.solution);
  r.indirect.objective = indirect_objective(*bvp, c.solution);
  r.indirect.arcs = ma->arcs(r.indirect.trajectory);
  // 3. Verification on the expanded problem, with the arc checks.
  r.indirect.verification = verify(expanded, r.indirect.trajectory, options.verify);
  r.conditions = ma->check(r.indirect.trajectory);
  add_arc_checks(r.conditions, multi_arc.tolerances, &r.indirect.verification);
  if (!r.indirect.verification.passed) r.message = "multi-arc indirect not verified: " + r.indirect.verification.failures();
  return r;
}

}  // namespace libopt
