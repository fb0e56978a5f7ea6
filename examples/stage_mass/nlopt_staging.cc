#include "nlopt_staging.h"

namespace stage_mass_driver {

using libopt::stage_mass::StagingNlp;
using libopt::stage_mass::StagingNlpRun;

libopt::NloptOptions default_staging_nlopt_options() {
  libopt::NloptOptions o;
  o.ftol_rel = 1e-15;
  o.xtol_rel = 1e-12;
  o.max_evaluations = 500;
  o.feasibility_tolerance = 1e-11;
  return o;
}

NloptStagingResult solve_nlopt_staging(const libopt::stage_mass::StagingProblem& problem,
                                       const libopt::NloptOptions& options, double bound_tolerance) {
  NloptStagingResult r;
  int solves = 0;
  auto solver = [&](const StagingNlp& nlp, const Eigen::VectorXd& x0) {
    const libopt::NloptResult a = libopt::nlopt_minimize(nlp.statement(), x0, options);
    (solves++ == 0 ? r.full : r.reduced) = a.summary;
    StagingNlpRun run;
    run.status = a.summary.usable() ? libopt::Status::kConverged : a.summary.status;
    run.message = a.summary.brief_report() + ": " + a.summary.message;
    run.x = a.x;
    run.evaluations = a.summary.evaluations;
    return run;
  };
  libopt::stage_mass::StagingNlpResult s = libopt::stage_mass::solve_staging_nlp(problem, solver, bound_tolerance);
  r.solution = std::move(s.solution);
  r.full_lambda = std::move(s.full_lambda);
  return r;
}

}  // namespace stage_mass_driver
