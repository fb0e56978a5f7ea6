#pragma once
// Bang–bang and bang–singular–bang problems solved on their control
// structure (libopt/multi_arc.h):
//  1. the direct transcription re-solved on the structure (bang arcs pinned
//     to their bound, singular arcs free, switching times NLP variables),
//     from the caller's guess split at the plan's switching times; its
//     costate estimates start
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

struct MultiArcAnswer {
  bool solved = false;        // the back-end converged
  double objective = NAN;     // J as stated
  OcpTrajectory trajectory;   // of the expanded problem (one phase per arc)
  Verification verification;  // on the expanded problem (+ arc checks for the indirect answer)
  std::vector<Arc> arcs;      // solved arcs, original phases
  SolveStep step;
};

struct MultiArcResult {
  std::shared_ptr<const MultiArcProblem> formulation;
  MultiArcAnswer direct, indirect;
  ArcConditions conditions;   // of the indirect answer
  std::string message;        // what failed, or ""
};

// `guess` is a guess of the original problem (e.g. to_guess of a direct
// solution); `method` kShooting adds multiple shooting after collocation.
MultiArcResult solve_multi_arc(const OcpProblem& problem, const std::vector<ArcPlan>& plans, const Guess& guess,
                               const SolveOptions& options = {}, const MultiArcTolerances& tolerances = {});

// The arc checks of `conditions` as verification checks.
void add_arc_checks(const ArcConditions& conditions, const MultiArcTolerances& tolerances, Verification* v);

}  // namespace libopt
