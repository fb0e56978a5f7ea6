#pragma once
// The indirect steps of the one-call strategy: a Guess as the MPBVP's
// starting point, collocation and shooting runs reported as SolveSteps, and
// an indirect solution's trajectory and objective in physical units.
#include <functional>
#include <string>

#include "libopt/indirect.h"
#include "libopt/indirect_guess.h"
#include "libopt/solve.h"

namespace libopt {

struct IndirectOutcome {
  bool converged = false;
  MpbvpSolution solution;
  SolveStep step;
};


IndirectOutcome run_collocation(const IndirectMpbvp& bvp, const MpbvpSolution& start, const SolveOptions& options,
                                const std::string& label);
IndirectOutcome run_shooting(const IndirectMpbvp& bvp, const MpbvpSolution& start, const SolveOptions& options,
                             const std::string& label);

// Collocation at the homotopy parameter's start from `start`, then
// continuation (libopt::continuation, collocation as the corrector, a
// coarser defect on the way) to the stated value, and a final collocation
// at the requested tolerance. `say` reports each continuation step and may
// cancel (false). The step carries the totals.
IndirectOutcome run_indirect_homotopy(const OcpProblem& stated, const Guess& guess, const SolveOptions& options,
                                      const std::function<bool(const std::string&)>& say);

// The solution's trajectory with path constraints, ν and parameters filled.
OcpTrajectory indirect_trajectory(const IndirectMpbvp& bvp, const MpbvpSolution& solution);

// J = Σ φ_e + Σ_k ∫ L_k dt (physical): Simpson's rule on every mesh interval,
// the midpoint state and costate from the cubic Hermite interpolant of the
// MPBVP solution and the control minimising H there.
double indirect_objective(const IndirectMpbvp& bvp, const MpbvpSolution& solution);

}  // namespace libopt
