#pragma once
// A back-end's result as a benchmark Outcome: status, iterations, residual
// and evaluation counts from its Summary; the objective is the caller's
// (the physical quantity of the problem, which no solver knows).
#include "cases.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/shooting.h"
#include "libopt/solve.h"

namespace bench {

Outcome outcome_of(const libopt::CollocationResult& r, double objective);
Outcome outcome_of(const libopt::ShootingResult& r, double objective);
Outcome outcome_of(const libopt::DirectResult& r, double objective);
// A libopt::solve result: status (converged = verified), counts summed over
// the steps, the direct steps' time split, libopt::verify's event residual;
// the objective is left to the caller.
Outcome outcome_of(const libopt::SolveResult& r);

// A solve started from another's result (direct → indirect): the second's
// status, objective and residual; iterations and evaluation counts summed.
Outcome handoff(const Outcome& first, const Outcome& second);

}  // namespace bench
