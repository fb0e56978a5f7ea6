#pragma once
// The minimum-violation form of a problem: chosen constraints of one event,
// ψ_e,i = 0, leave the constraint set and enter the cost as a least-squares
// penalty in their scaled units (EventOptions::constraint_scale s_i):
//
//   J' / cost_scale' = w · J / cost_scale + ½ Σ_i (ψ_e,i / s_i)²
//
// Any back-end then returns the closest point to those conditions that the
// dynamics, bounds and remaining constraints allow — the evidence that a
// target is unreachable, and how far it is missed. The objective weight
// w > 0 keeps the problem well posed where many controls reach the same
// closest point (it picks the best of them); make it small (e.g. 1e-4) so
// that it barely moves the closest point. For a reachable target the
// penalty's minimum is then within O(w) of it.
//
// The relaxed event keeps its other constraints, its time (fixed or free)
// and its own cost; every phase is shared with the original problem.

#include <vector>

#include "libopt/ocp.h"

namespace libopt {

// Returns `problem` with constraints `relaxed` (indices into ψ of event
// `event`; empty: all of them) moved into the cost. Throws
// std::invalid_argument naming what is wrong (event out of range, an index
// out of range or repeated, w not positive and finite, problem invalid).
OcpProblem relax_event_constraints(const OcpProblem& problem, int event,
                                   std::vector<int> relaxed = {},
                                   double objective_weight = 1e-4);

// The minimum-peak-violation form of the path constraints: one new free
// static parameter s ≥ 0 ("path_violation", appended after the problem's
// parameters) relaxes every path constraint of every phase to g_c ≤ s, and
// enters the cost as
//
//   J' / cost_scale' = w · J / cost_scale + s.
//
// A back-end that enforces path constraints (direct transcription) then
// returns the smallest peak max g the dynamics, bounds and event
// constraints allow (s = 0 when the constraints can be met; a linear
// penalty is exact, so w only picks among the controls of that peak) —
// the evidence that a path constraint cannot be met, and by how much.
// *parameter (when not null) receives the index of s. Throws
// std::invalid_argument when the problem is invalid, has no path
// constraint, or w is not positive and finite.
// `lower` is the bound s ≥ lower: 0 gives the violation; below 0 (e.g. −1
// for g = q/q_ref − 1) s is the smallest achievable peak of g even where
// the constraints can be met.
OcpProblem relax_path_constraints(const OcpProblem& problem, double objective_weight = 1e-4,
                                  int* parameter = nullptr, double lower = 0.0);

}  // namespace libopt
