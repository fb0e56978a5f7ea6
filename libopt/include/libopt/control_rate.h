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

#include "libopt/phase.h"

namespace libopt {

// Throws std::invalid_argument for a null model, a control index out of
// range or a negative weight.
std::shared_ptr<const PhaseModel> make_control_rate_phase(std::shared_ptr<const PhaseModel> base, int control,
                                                          double weight);

}  // namespace libopt
