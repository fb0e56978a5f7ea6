#pragma once
// The MPBVP start of an indirect problem (libopt/indirect.h) from a guess in
// physical units (libopt/guess.h), for any back-end that solves the MPBVP.

#include "libopt/guess.h"
#include "libopt/indirect.h"
#include "libopt/mpbvp.h"

namespace libopt {

// y = (x̃, λ̃_p = 0, λ̃) on the guess's mesh (λ̃ = 0 where the guess has no
// costates); P = free event times (scaled) from the guess's event times (or
// the statement's), ν̃ = ν C / J per event from the guess's ν (0 where it
// has none), free parameters from the guess (or the statement's values).
// The guess must fit the problem (Guess::validate; not checked here).
MpbvpSolution indirect_guess(const IndirectMpbvp& bvp, const Guess& guess);

}  // namespace libopt
