#pragma once
// The multi-arc formulation of a problem whose control is bang–bang or
// bang–singular–bang: each arc becomes a phase of its own, whose start is a
// free switching time, and on each arc the control follows the arc's law
// instead of the pointwise minimum of H (which does not determine a
// singular control, and makes the MPBVP's right-hand side jump at a switch).
//
// Given a problem and, per phase, the sequence of arcs of its control
// (kinds lower / upper bound, singular, interior = regular minimum of H)
// with switching-time guesses, expanded() is an OcpProblem with one phase
// per arc (the phase's statement shared), the original events at the
// original phase ends, and at every junction an event
//   ψ = x⁺ − x⁻ = 0   at a free time t_s.
// IndirectMpbvp(expanded(), indirect_options()) then generates exactly the
// conditions of the theory: continuity of the states, of the costates
// (λ⁻ = −ν = λ⁺) and of H at the free junction time. On an affine H,
// H(t_s⁺) − H(t_s⁻) = S (u⁺ − u⁻) with S = H_u the switching function, so
// H continuity is
//   * at a bang–bang switch: S(t_s) = 0;
//   * at the entry and the exit of a singular arc: S = 0 at both ends.
// On the singular arc u = u_s(x, λ, t) solves S̈ = 0 (libopt/switching.h,
// AD of the statement, exact Jacobian); S̈ ≡ 0 makes S linear in t on
// the arc, so S = 0 at both ends is S ≡ 0 and Ṡ ≡ 0 (entry S = Ṡ = 0).
// An arc of order ≥ 2 (u absent from S̈: chattering, Fuller's phenomenon)
// is refused by the singular law with a message saying so.
//
// The direct path re-solves on the structure with direct_problem(): the
// same expanded problem, bang arcs with their control pinned to the bound
// (lower = upper), singular and interior arcs with the stated bounds, the
// switching times free NLP variables: smooth controls on every arc, so the
// transcription's accuracy is that of a smooth problem.
//
// Restrictions (checked, std::invalid_argument): a phase with arcs has one
// control, with finite bounds; singular arcs need a phase stated with
// make_switching_phase(); free static parameters are not supported.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/guess.h"
#include "libopt/indirect.h"
#include "libopt/indirect_guess.h"
#include "libopt/mpbvp.h"
#include "libopt/ocp.h"
#include "libopt/trajectory.h"

namespace libopt {

// The arcs of one phase's control, in time order.
struct ArcPlan {
  int phase = 0;
  int control = 0;
  std::vector<ArcKind> kinds;           // at least one
  std::vector<double> switching_times;  // s, kinds.size() − 1, increasing, inside the phase
};

// The arc plans of a detected structure (libopt/arc_structure.h): every
// phase whose control has a bound or singular arc (phases with several
// controls are left out, with a line in *why when it is given). A bound arc
// between two singular arcs is taken for the direct solution's chattering
// on one singular arc (a coarse mesh rings onto the bound) and merged.
std::vector<ArcPlan> arc_plans(const std::vector<Arc>& arcs, const OcpProblem& problem, std::string* why = nullptr);

// The plans with every singular arc between two opposite bound arcs
// replaced by one switch at its middle: a direct solution's bang–bang
// switch spread over a few mesh points reads as a short singular arc (the
// Hamiltonian is affine there too). The second candidate when the
// detected plans do not solve or verify; empty when no plan changes.
std::vector<ArcPlan> bang_bang_plans(const std::vector<ArcPlan>& plans);

// What the switching-function checks of a solved multi-arc trajectory found
// (scaled units: S̃ = (T/J) S, the Kelley value −∂S̈̃/∂u with t̃ derivatives).
struct ArcConditions {
  double bang_sign = 0.0;        // max wrong-signed S̃ on bang arcs (S̃ ≥ 0 on lower, ≤ 0 on upper)
  std::string bang_where;
  double singular_residual = 0.0;  // max |S̃| on singular arcs
  std::string singular_where;
  double kelley = INFINITY;      // min of −∂S̈̃/∂u over singular arcs (≥ 0 required; ∞: none)
  std::string kelley_where;
  bool has_singular = false;
  bool ok = true;
  std::string error;
};

class MultiArcProblem {
 public:
  // Throws std::invalid_argument when a plan does not fit the problem.
  MultiArcProblem(const OcpProblem& problem, std::vector<ArcPlan> plans);

  const OcpProblem& original() const { return original_; }
  const OcpProblem& expanded() const { return expanded_; }
  // The control laws of the arcs (for IndirectMpbvp(expanded(), ...)).
  IndirectOptions indirect_options(IndirectOptions base = {}) const;
  // expanded() with the bang arcs' control pinned to their bound. With
  // rate_weight ε > 0 the singular arcs are regularised for the direct
  // path: on each the control becomes a state driven by its rate w
  // (libopt/control_rate.h), within the control's bounds, with the cost
  //   J̃ += ε ∫ (dũ/dt̃)² dt̃,   ũ = u / (u_max − u_min), t̃ = t / T
  // (scaled units of libopt/scaling.h): the transcription's singular
  // control cannot ring, and the junction of a singular arc, where the
  // unregularised objective is flat, is where the smooth control meets
  // the bang arc. The answer of the stated problem is the limit ε → 0
  // (solve_multi_arc continues ε down, warm-started).
  OcpProblem direct_problem(double rate_weight = 0.0) const;
  // A trajectory of direct_problem(ε > 0) as one of expanded(): the control
  // of a regularised arc is its state again (costate rows dropped).
  OcpTrajectory unregularised(const OcpTrajectory& regularised) const;
  // The regularisation term of J (physical) along a direct solution of
  // direct_problem(ε): Simpson's rule on its (node, midpoint, node) points,
  // as the transcription integrates running costs.
  double rate_penalty(const OcpTrajectory& regularised, double rate_weight) const;

  int num_arcs() const { return static_cast<int>(arcs_.size()); }
  int arc_phase(int arc) const { return arcs_[arc].phase; }  // original phase
  ArcKind arc_kind(int arc) const { return arcs_[arc].kind; }
  int arc_control(int arc) const { return arcs_[arc].control; }  // −1: no plan for the phase
  // Expanded event of original event e.
  int expanded_event(int e) const { return event_map_[e]; }
  // "upper [0, 1] – lower [1, 2]" per planned phase, from a solved trajectory of expanded().
  std::string describe(const OcpTrajectory& expanded) const;

  // A guess of the original problem split at the plan's switching times
  // (junction ν = −λ(t_s) where the guess has costates; controls on bang
  // arcs at their bound).
  Guess split(const Guess& original) const;
  // A solved trajectory of expanded() as one of the original problem: the
  // arcs of a phase concatenated (a junction's time appears twice, with the
  // control's values on both sides).
  OcpTrajectory merge(const OcpTrajectory& expanded) const;
  // The arcs of a solved trajectory of expanded(), in original phases.
  std::vector<Arc> arcs(const OcpTrajectory& expanded) const;
  // Switching-function checks along a solved trajectory of expanded().
  ArcConditions check(const OcpTrajectory& expanded) const;

 private:
  struct ArcInfo {
    int phase = 0;
    int control = -1;
    ArcKind kind = ArcKind::kInterior;
  };
  OcpProblem original_, expanded_;
  std::vector<ArcPlan> plans_;
  std::vector<ArcInfo> arcs_;
  std::vector<int> event_map_;     // original event → expanded event
  std::vector<int> first_arc_;     // original phase → its first arc
};

}  // namespace libopt
