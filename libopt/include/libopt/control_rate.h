#pragma once
// A phase whose control u_c is made a state, driven by its rate w = du_c/dt
// as the new control, with the running cost c w² added:
//   states (x, u_c), controls u with u_c replaced by w,
//   (x, u_c)' = (f(t, x, u, p), w),   L' = L(t, x, u, p) + c w².
// The regularisation of a singular arc on the direct path: with the
// control a state, the transcription cannot ring node to node (a period-2
// oscillation costs c w² ~ c (amplitude/Δt)²), and where the unregularised
// problem is flat (the position of a junction inside a phase whose
// control may also sit on its bound) the rate penalty picks the smooth
// answer. Continued c → 0 it converges to the singular arc (see
// libopt/multi_arc.h, MultiArcProblem::direct_problem).
//
// Values and first and second derivatives are those of the wrapped model,
// re-indexed: with PhaseVariables::kAll the columns are (x, u_c, u with w
// at c, t, p); with kControls (u with w at c). f's new row and the penalty
// add only constants and 2c to the derivatives.
#include <memory>
#include <vector>

#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/phase.h"
#include "libopt/trajectory.h"

namespace libopt {

// Throws std::invalid_argument for a null model, a control index out of
// range or a negative weight.
std::shared_ptr<const PhaseModel> make_control_rate_phase(std::shared_ptr<const PhaseModel> base, int control,
                                                          double weight);

// The options of such a phase from the wrapped phase's `o` (n states):
// the control's bounds become the new state's (its scale the larger bound
// magnitude, 1 when unbounded), the rate is unbounded, names follow
// ("beta" → state "beta", control "dbeta/dt").
PhaseOptions control_rate_options(PhaseOptions o, int num_states, int control);

// The rate form of a whole statement: in every phase k with
// control[k] ≥ 0 that control becomes the phase's last state, driven by
// its rate, with `weight` · rate² added to the running cost (physical
// units, the same weight in every such phase). Events, parameters and
// scales are unchanged: an event sees the extra state and constrains only
// what it constrained, so the state is free at the phase ends (the control
// may still jump at an event). The direct path's remedy for a control that
// rings on a constrained or singular arc; see docs/solve.md.
// Throws std::invalid_argument for a wrong-sized `control` or an index out
// of range.
OcpProblem with_control_rates(const OcpProblem& problem, const std::vector<int>& control, double weight);

// A guess of `problem` as a guess of with_control_rates(problem, control,
// ·): each rated control (from the guess's controls, smoothed by a 1-2-1
// filter, which removes a node-to-node oscillation) is appended to the
// states, its rate by differences replaces it. Costates, ν and the NLP
// warm start are dropped (they belong to the other statement). Throws
// std::invalid_argument when a rated phase's guess has no controls.
Guess to_control_rate_guess(const OcpProblem& problem, const std::vector<int>& control, const Guess& guess);

// A trajectory of the rate form as a trajectory of `problem`: the extra
// state back as the control, the rate dropped (costates of the extra
// state, H and H_uu cleared in those phases).
OcpTrajectory from_control_rates(const OcpProblem& problem, const std::vector<int>& control,
                                 const OcpTrajectory& rate_form);

}  // namespace libopt
