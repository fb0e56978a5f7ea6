#pragma once
// One call from a problem statement to a verified optimum.
//
//   libopt::SolveResult r = libopt::solve(problem);           // kAuto, no guess
//   if (!r.verified) report(r.message);                        // says what failed
//   use(r.objective, r.trajectory);                            // physical units
//
// kAuto, with no guess or a guess without costates:
//  1. direct transcription (Ipopt) from the guess (the default guess when
//     none is given, see default_guess());
//  2. if it fails and the problem declares a homotopy parameter: direct at
//     the parameter's homotopy start, then continuation along it to the
//     stated value (each step warm-started from the last);
//  3. when the direct solution's control structure (libopt/arc_structure.h)
//     is bang–bang or bang–singular–bang on phases with one bounded
//     control (every arc of such a phase on a bound or singular, no free
//     parameters): solve_multi_arc (libopt/multi_arc_solve.h) on that
//     structure; its verified answer is returned (method "multi-arc
//     collocation"), merged into the stated phases (a junction's time
//     twice, the control's values on both sides), with the verification
//     of the expanded problem plus the switching-function and Kelley
//     checks, the solved arcs in SolveResult::arcs and the structure in
//     the message; otherwise (or when it does not verify) step 4;
//  4. the direct solution's costate estimates (and free-parameter values)
//     start collocation (the handoff), which converges the exact indirect
//     optimum; what the indirect path does not enforce (path constraints,
//     state bounds, bounds of free parameters) verification checks;
//  5. verify() the result; the first verified answer of (indirect,
//     direct) is returned, else the best unverified one with its failures.
// Free parameters at a bound where the indirect path starts (the direct
// solution's values, or the guess's) are held there: the indirect path
// solves the statement with them fixed (libopt/parameter_analysis.h), and
// verification checks the sign of their dJ/dp against the original
// statement (SolveResult::held_parameters, the message says so).
// With a guess that has costates, kAuto tries collocation from it first
// (as kCollocation does: if that fails and the problem declares a homotopy
// parameter, collocation at the parameter's start and continuation to its
// stated value) and falls back to the sequence above. Every step is
// reported in SolveResult::steps.
//
// Thread safety: solve() may be called from several threads at once on
// different problems; calls that use the direct path are serialised
// internally (Ipopt with MUMPS is not re-entrant). Results are
// deterministic: the same input gives the same result bit for bit.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/guess.h"
#include "libopt/logging.h"
#include "libopt/ocp.h"
#include "libopt/status.h"
#include "libopt/trajectory.h"
#include "libopt/verify.h"

#if __has_include("libopt/solvers/collocation.h")
#include "libopt/solvers/collocation.h"
#endif
#if __has_include("libopt/solvers/shooting.h")
#include "libopt/solvers/shooting.h"
#endif
#if __has_include("libopt/solvers/direct.h")
#include "libopt/solvers/direct.h"
#endif

namespace libopt {

enum class SolveMethod {
  kAuto,                    // see the top of this file
  kDirect,                  // direct transcription only, verified by re-simulation
  kCollocation,             // indirect, collocation from the guess
  kShooting,                // indirect, collocation then multiple shooting
  kDirectThenCollocation,   // direct, handoff, collocation
  kDirectThenShooting,      // direct, handoff, multiple shooting
};
std::string to_string(SolveMethod method);  // "auto", "direct", "collocation", ...
// Parses the names to_string gives (and "direct+indirect" for
// kDirectThenCollocation); false for anything else.
bool parse_solve_method(const std::string& name, SolveMethod* method);

// What a solve is doing, for progress lines; returning false cancels the
// solve (status kUserAbort).
struct SolveProgress {
  std::string step;     // e.g. "direct", "continuation", "collocation"
  std::string message;  // one line
};
using SolveProgressCallback = std::function<bool(const SolveProgress&)>;

struct SolveOptions {
  SolveMethod method = SolveMethod::kAuto;
  // Points per phase of the default guess (and of a guess's resampling).
  int guess_points = 21;
  // Back-end options (defaults as each back-end documents them, except
  // where solve() says otherwise).
#if __has_include("libopt/solvers/direct.h")
  DirectOptions direct;
#endif
#if __has_include("libopt/solvers/collocation.h")
  CollocationOptions collocation;
#endif
#if __has_include("libopt/solvers/shooting.h")
  ShootingOptions shooting;
#endif
  // A direct optimum that fails verification on a problem with path
  // constraints (typically a control ringing node to node on a constrained
  // arc, so that its re-simulation drifts off) is solved again in the
  // control-rate form of its path-constrained phases (control_rate.h: the
  // ringing control, else the first, becomes a state driven by its rate,
  // with weight · rate² added to the running cost), from the ringing
  // solution smoothed, with mesh refinement, at each weight in turn, each
  // warm-started from the last, with Ipopt's barrier parameter capped at
  // 1e-3 unless direct.max_barrier_parameter is set (each starts next to a
  // solution). The last verified one is the answer, mapped
  // back to the statement (method "direct (control-rate form)"; objective
  // J as stated, the penalty taken off). Its bias is O(weight). Empty: off.
  std::vector<double> control_rate_weights = {1e-2, 1e-3};
  // Continuation along the homotopy parameter (kAuto's fallback).
  bool homotopy_fallback = true;
  int max_homotopy_steps = 60;
  VerifyTolerances verify;
  SolveProgressCallback progress;
  LogCallback log;
  bool validate(std::string* why) const;
};

// One step of the strategy.
struct SolveStep {
  std::string method;   // "direct", "collocation", "shooting", "continuation", "verify"
  Status status = Status::kSolverFailure;
  std::string message;
  int iterations = 0;
  std::int64_t function_evaluations = 0;  // pointwise rhs (indirect) or NLP g (direct)
  std::int64_t jacobian_evaluations = 0;
  std::int64_t hessian_evaluations = 0;
  double wall_time_s = 0.0;
  // Direct steps: where the solve's time went (DirectSummary's
  // evaluation_time_s, ipopt_time_s, mesh_time_s); 0 on other steps.
  double evaluation_time_s = 0.0, ipopt_time_s = 0.0, mesh_time_s = 0.0;
};

struct SolveResult {
  Status status = Status::kSolverFailure;  // kConverged only when verified
  std::string message;
  double objective = 0.0;       // J as stated (a maximisation of m stated as min −m gives −m)
  bool verified = false;
  Verification verification;
  std::string method;           // the path of the returned trajectory ("collocation", "direct", ...)
  OcpTrajectory trajectory;     // physical units
  Eigen::VectorXd free_parameters;  // values of the free parameters, in order
  // Free parameters the indirect path held at an active bound (indices
  // among the statement's parameters; empty for a direct result). See
  // "Free parameters at a bound" in docs/solve.md.
  std::vector<int> held_parameters;
  std::vector<Arc> arcs;        // control structure: the direct solution's detected arcs, or the
                                // solved arcs of a multi-arc answer
  NlpWarmStart nlp;             // the direct path's NLP point and multipliers (reserved)
  std::vector<SolveStep> steps;
  double wall_time_s = 0.0;     // statement to verified solution
  // Sums over the steps.
  int iterations() const;
  std::int64_t function_evaluations() const;
  std::int64_t jacobian_evaluations() const;
  std::int64_t hessian_evaluations() const;
  std::string brief_report() const;
  std::string full_report() const;
};

SolveResult solve(const OcpProblem& problem, const SolveOptions& options = {},
                  const Guess* guess = nullptr);

// The guess kAuto starts from when none is given (see guess_default.cc):
// event states that satisfy every event constraint and change as little
// as the constraints allow, spread over the phases in proportion to their
// durations (a minimum-norm solve over all event states), states linear in
// time between them, and the controls that best fit those state rates
// (least squares of the dynamics defect, inside the control bounds).
Guess default_guess(const OcpProblem& problem, int points_per_phase = 21);

// The guess with controls filled in where a phase has none (u empty), by
// the same fit as default_guess: at each point, the controls that best fly
// the guessed states' rate (central differences). Phases that have
// controls are kept. solve() applies it before every direct step, so a
// states-only guess (e.g. a cold start built for the indirect path) starts
// Ipopt from controls that fly it rather than from the middle of the bounds.
Guess with_fitted_controls(const OcpProblem& problem, Guess guess);

// The result as the guess of another solve (warm start).
Guess to_guess(const OcpProblem& problem, const SolveResult& result);

}  // namespace libopt
