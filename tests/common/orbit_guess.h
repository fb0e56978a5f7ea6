#pragma once
// The orbit-transfer cold start used across the tests: the problem's spiral
// state guess with constant costates.
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"

namespace libopt::testing {

inline MpbvpSolution orbit_cold_guess(const IndirectMpbvp& bvp,
                                      const orbit_raising::Parameters& p = {}, int nodes = 21) {
  PhaseGuess g;
  static_cast<StateGuess&>(g) = orbit_raising::spiral_state_guess(p, nodes);
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  return bvp.make_guess({g});
}

}  // namespace libopt::testing
