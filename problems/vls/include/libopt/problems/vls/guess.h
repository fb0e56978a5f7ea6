#pragma once
// A first guess of the ascent's states: a smooth climb from the pad to the
// target orbit over the event-time guesses of make_problem, with the mass
// following its known burn profile. No costates: solvers add their own.
#include <vector>

#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/problems/vls/vehicle.h"

namespace libopt::vls {

std::vector<StateGuess> initial_state_guess(const Configuration& c, const OcpProblem& problem,
                                            int nodes_per_phase = 11);

// The cold start of the indirect path: those states and a constant costate
// per phase — in scaled units λ̃ = (−1, 0, −1, −1, 0) (the radius and both
// velocities cost time or mass; range and mass are free), given here in
// physical units. libopt::solve starts collocation from it (and, if that
// fails, continuation from the vacuum problem along aero_scale).
Guess cold_start_guess(const Configuration& c, const OcpProblem& problem, int nodes_per_phase = 11);

}  // namespace libopt::vls
