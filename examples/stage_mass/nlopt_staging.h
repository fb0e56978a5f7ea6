#pragma once
// The staging NLP solved by the generic NLopt adapter through the stage-mass
// module's active-bound strategy (libopt/problems/stage_mass/staging_nlp_solve.h),
// keeping NLopt's summaries for the driver's report.

#include "libopt/problems/stage_mass/staging_nlp_solve.h"
#include "libopt/solvers/nlopt_minimize.h"

namespace stage_mass_driver {

struct NloptStagingResult {
  libopt::stage_mass::StagingSolution solution;
  libopt::NloptSummary full;      // the full problem
  libopt::NloptSummary reduced;   // the reduced problem (empty if no bound is active)
  std::vector<double> full_lambda;  // λ of the full solve, before the reduced one
};

// Default options for the staging NLP: tight enough for 1e-8 on λ.
libopt::NloptOptions default_staging_nlopt_options();

// `bound_tolerance`: λ_k ≥ 1 − tol after the full solve counts as active.
NloptStagingResult solve_nlopt_staging(const libopt::stage_mass::StagingProblem& problem,
                                       const libopt::NloptOptions& options,
                                       double bound_tolerance = 1e-7);

}  // namespace stage_mass_driver
