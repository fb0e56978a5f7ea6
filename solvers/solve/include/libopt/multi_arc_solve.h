#pragma once
// Bang–bang and bang–singular–bang problems solved on their control
// structure (libopt/multi_arc.h):
//  1. the direct transcription re-solved on the structure (bang arcs pinned
//     to their bound, singular arcs free, switching times NLP variables),
//     from the caller's guess split at the plan's switching times; on a
//     structure with singular arcs, regularised (the control a state
//     driven by its rate, J̃ += ε ∫ (dũ/dt̃)² dt̃ on those arcs, see
//     MultiArcProblem::direct_problem) and continued along
//     MultiArcOptions::singular_rate_weights, each solve warm-started from
//     the last: unregularised, the transcription's singular control rings
//     and the junctions of a singular arc are not determined (the
//     objective is flat in them); the answer is the last ε's solution as
//     one of the stated problem (J without the penalty, the control the
//     rate state). Ringing of the answer's singular control is detected
//     (libopt/arc_structure.h) and reported in MultiArcAnswer::remarks;
//     its costate estimates start
//  2. collocation on the multi-arc MPBVP (exact: bound controls, singular
//     control from S̈ = 0 by AD, switching times from H continuity), then
//     multiple shooting when asked;
//  3. verification of each answer on the expanded problem (events,
//     junctions, Hamiltonian, re-simulation arc by arc: the control is
//     smooth on every arc) plus, for the indirect answer, the arc checks:
//     "switching_sign" (S̃ ≥ 0 on lower, ≤ 0 on upper arcs, scaled),
//     "singular_switching" (|S̃| on singular arcs) and "kelley" (the
//     generalised Legendre–Clebsch condition −∂S̈̃/∂u ≥ 0 on singular arcs;
//     H_uu = 0 there, so the Legendre–Clebsch check does not apply).
#include <memory>
#include <string>
#include <vector>

#include "libopt/multi_arc.h"
#include "libopt/solve.h"

namespace libopt {

struct MultiArcTolerances {
  double switching_sign = 1e-8;      // scaled S̃ of the wrong sign on a bang arc
  double singular_switching = 1e-6;  // max |S̃| on a singular arc
  double kelley = 0.0;               // −∂S̈̃/∂u must be at least this
};

struct MultiArcOptions {
  MultiArcTolerances tolerances;
  // The direct re-solve's regularisation of singular arcs: the weights ε,
  // solved in this order (a continuation to the last; each solve starts
  // from the previous one). Empty: no regularisation (the singular control
  // is a free NLP control, which rings). Measured on the sounding rocket
  // (docs/bang-bang.md): 1e-2 … 1e-7 brings the direct apogee and
  // switching times to the indirect ones within 1e-7 and 1e-4 relative
  // (the junction error falls like √ε; below ~3e-8 the transcription's
  // singular control is no longer held smooth and the answer degrades).
  std::vector<double> singular_rate_weights{1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  // The regularised solves' mesh target (DirectOptions::mesh_tolerance when
  // that is smaller): the junction positions need the singular arc's
  // smooth control resolved finer than the states. A solve that stops at
  // the refinement limit (kMeshLimit in its step; the sounding rocket's
  // last weight stalls at an estimate of 1e-6) still counts as solved:
  // the verification's re-simulation judges the answer.
  double singular_mesh_tolerance = 1e-7;
  // false: the direct re-solve only (no indirect answer).
  bool indirect = true;
};

struct MultiArcAnswer {
  bool solved = false;        // the back-end converged (direct: on its last mesh, see step.status)
  double objective = NAN;     // J as stated (the direct answer's without the regularisation term)
  OcpTrajectory trajectory;   // of the expanded problem (one phase per arc)
  Verification verification;  // on the expanded problem (+ arc checks for the indirect answer)
  std::vector<Arc> arcs;      // solved arcs, original phases
  SolveStep step;             // the totals of the path's steps
  // Direct answer: the last regularisation weight solved (0: none), the
  // ringing detected on its singular arcs (control units), and a sentence
  // saying both ("" when there is nothing to say).
  double rate_weight = 0.0;
  bool ringing = false;
  double ringing_amplitude = 0.0;
  std::string remarks;
};

struct MultiArcResult {
  std::shared_ptr<const MultiArcProblem> formulation;
  MultiArcAnswer direct, indirect;
  ArcConditions conditions;   // of the indirect answer
  std::vector<SolveStep> steps;  // every back-end run, in order
  std::string message;        // what failed, or ""
};

// `guess` is a guess of the original problem (e.g. to_guess of a direct
// solution); `method` kShooting adds multiple shooting after collocation.
// The direct solves hold the lock solve() holds around Ipopt (not
// re-entrant): concurrent calls of solve() and solve_multi_arc() are safe.
MultiArcResult solve_multi_arc(const OcpProblem& problem, const std::vector<ArcPlan>& plans, const Guess& guess,
                               const SolveOptions& options = {}, const MultiArcOptions& multi_arc = {});

// The arc checks of `conditions` as verification checks.
void add_arc_checks(const ArcConditions& conditions, const MultiArcTolerances& tolerances, Verification* v);

}  // namespace libopt
