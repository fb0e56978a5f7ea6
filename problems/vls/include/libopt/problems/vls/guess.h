#pragma once
// A first guess of the ascent's states: a smooth climb from the pad to the
// target orbit over the event-time guesses of make_problem, with the mass
// following its known burn profile. No costates: solvers add their own.
#include <vector>

#include "libopt/ocp.h"
#include "libopt/problems/vls/vehicle.h"

namespace libopt::vls {

std::vector<StateGuess> initial_state_guess(const Configuration& c, const OcpProblem& problem,
                                            int nodes_per_phase = 11);

}  // namespace libopt::vls
