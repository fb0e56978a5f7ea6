#pragma once
// The switching structure of a solved trajectory: per phase and control, the
// sequence of arcs — on the lower or upper bound, interior and regular
// (H_uu > 0), or singular (interior while the Hamiltonian is affine in the
// control, H_uu = 0) — with estimated switching times, and whether the
// control rings (chatters) on its interior arcs, the usual symptom of a
// singular arc solved pointwise or of a direct transcription.
//
// Classification, per point j of a phase and control i:
//   * at a bound when |u − bound| ≤ bound_tolerance · scale, scale the
//     bound range (hi − lo) or, with one finite bound, max(1, |bound|);
//   * otherwise interior; singular when |H̃_uu(i, i)| ≤ singular_curvature,
//     H̃ = L̃ + λ̃ᵀ f̃ the scaled Hamiltonian (libopt/scaling.h) evaluated by
//     the phase's AD at the trajectory's (t, x, u, λ). Without costates
//     (empty or NaN λ) the control is singular only if L and every f_k are
//     affine in it, i.e. H is affine for any costate. A component of a
//     unit-norm group (PhaseOptions::unit_vector_controls) uses the
//     Lagrangian's curvature on the group's sphere instead (|b| when H̃ =
//     bᵀu_g + …), NaN without costates.
// Consecutive points of one class form an arc. Switching times:
//   * between opposite bounds: the zero of the switching function H̃_u,
//     interpolated linearly between the two points where it changes sign
//     (costates given), else the crossing of the middle of the bounds by
//     the control, interpolated linearly; up to transition_points interior
//     points between the two bound arcs are such a crossing, not an arc;
//   * between a bound and a regular interior arc: the interior arc's last
//     two points extrapolated linearly to the bound (the control is
//     continuous there), kept inside the gap between the two arcs' points;
//   * otherwise (e.g. bang → singular, where the control jumps): the middle
//     of the gap between the two arcs' points.
// Ringing: on an interior arc, a reversal is a sign change between
// successive control differences both at least ringing_tolerance · scale
// (scale as above, or max(1, max |u| on the arc) when unbounded); a run of
// at least ringing_min_reversals reversals at most two differences apart
// (a period of 2–4 points) is ringing. Its amplitude is half the largest
// difference at such a reversal (a for u = s + a·(−1)^j).

#include <string>
#include <vector>

#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/trajectory.h"

namespace libopt {

struct ArcStructureOptions {
  // Relative distance to a bound within which a point is on the bound.
  double bound_tolerance = 1e-6;
  // |H̃_uu| at or below this (scaled Hamiltonian per control unit squared)
  // counts as zero: an affine Hamiltonian gives zero up to roundoff, the
  // VLS ascent's regular pitch control about 0.2 and more.
  double singular_curvature = 1e-8;
  // Interior points between two arcs on opposite bounds that are taken as
  // the crossing of a switch rather than an arc of their own.
  int transition_points = 2;
  // Ringing thresholds (see above).
  double ringing_tolerance = 1e-3;
  int ringing_min_reversals = 3;
};

// One detected arc and what the detection saw on it.
struct DetectedArc {
  Arc arc;                          // phase, control, kind, [t_begin, t_end] (s)
  int first_point = 0;              // indices into the phase trajectory's points
  int last_point = 0;
  double max_abs_curvature = 0.0;   // max |H̃_uu(i, i)| over the arc's points (NaN: not evaluated)
  bool ringing = false;
  double ringing_amplitude = 0.0;   // control units (0 without ringing)
  int reversals = 0;                // reversals in ringing runs
};

struct ControlArcs {
  int phase = 0;
  int control = 0;
  std::vector<DetectedArc> arcs;      // in time order, covering the phase
  std::vector<double> switching_times;  // s, between consecutive arcs
  bool ringing = false;
  double ringing_amplitude = 0.0;     // largest over the arcs
  // e.g. "upper [0, 0.022] – singular [0.022, 0.075] – lower [0.075, 0.2]"
  // (times in s, kinds "lower", "upper", "interior", "singular", then
  // "; ringing on singular [..] (amplitude a)" when detected).
  std::string description;
};

struct ArcStructure {
  std::vector<ControlArcs> controls;  // phase by phase, control by control
  bool ringing = false;
  double ringing_amplitude = 0.0;
  bool used_costates = true;          // false: some phase had no usable λ
  // One line per phase and control: "phase 0 (stage 1), control beta: ...".
  std::string description;
  // Every arc, in order (what Guess::arcs carries between solves).
  std::vector<Arc> arcs() const;
};

// Short label of an arc kind as used in descriptions ("lower", "upper",
// "interior", "singular").
std::string arc_label(ArcKind kind);

// Detects the arcs of every control of `trajectory`, a solution of
// `problem` (physical units, as OcpTrajectory holds it). Throws
// std::invalid_argument when the trajectory does not fit the problem
// (phase count, control and state rows, point counts, increasing times).
ArcStructure detect_arc_structure(const OcpProblem& problem, const OcpTrajectory& trajectory,
                                  const ArcStructureOptions& options = {});

}  // namespace libopt
