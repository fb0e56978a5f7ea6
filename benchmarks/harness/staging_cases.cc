// Stage-mass optimisation (Tewari 8.5, 8.6): the Lagrange closed form (the
// reference), Tewari's sweep, and the staging NLP through NLopt with the
// stage-mass module's active-bound strategy, as the stage_mass driver runs them.
#include <cmath>

#include "cases.h"
#include "libopt/problems/stage_mass/designs.h"
#include "libopt/problems/stage_mass/lagrange.h"
#include "libopt/problems/stage_mass/staging_nlp_solve.h"
#include "libopt/problems/stage_mass/sweep.h"
#include "libopt/solvers/nlopt_minimize.h"

namespace bench {

using libopt::stage_mass::StagingProblem;
using libopt::stage_mass::StagingSolution;

namespace {

// The objective is the total payload ratio λ_T (maximised); the residual
// the relative miss of the Δv equation, the problem's one constraint.
// The stage_mass driver's NLopt settings: tight enough for 1e-8 on λ.
StagingSolution solve_by_nlopt(const StagingProblem& p) {
  libopt::NloptOptions options;
  options.ftol_rel = 1e-15;
  options.xtol_rel = 1e-12;
  options.max_evaluations = 500;
  options.feasibility_tolerance = 1e-11;
  auto solver = [&](const libopt::stage_mass::StagingNlp& nlp, const Eigen::VectorXd& x0) {
    const libopt::NloptResult a = libopt::nlopt_minimize(nlp.statement(), x0, options);
    libopt::stage_mass::StagingNlpRun run;
    run.status = a.summary.usable() ? libopt::Status::kConverged : a.summary.status;
    run.message = a.summary.brief_report();
    run.x = a.x;
    run.evaluations = a.summary.evaluations;
    return run;
  };
  return libopt::stage_mass::solve_staging_nlp(p, solver).solution;
}

Outcome outcome_of(const StagingProblem& p, const StagingSolution& s) {
  Outcome o;
  o.converged = s.usable();
  o.message = s.message;
  o.objective = s.lambda_T;
  if (!s.lambda.empty())
    o.max_residual = std::fabs(libopt::stage_mass::delta_v_mps(p, s.lambda) - p.delta_v_mps) / p.delta_v_mps;
  o.function_evaluations = s.evaluations;  // rocket-equation or NLP objective evaluations
  return o;
}

std::vector<Case> design_cases(const libopt::stage_mass::StagingDesign& d) {
  const std::string problem = "stage_mass_" + d.name;
  const std::string reference = problem + "/lagrange";
  const StagingProblem p = d.problem;
  return {
      {problem, "lagrange", 1, reference,
       [=]() { return outcome_of(p, libopt::stage_mass::solve_lagrange(p).solution); }},
      {problem, "nlopt", 1, reference,
       [=]() { return outcome_of(p, solve_by_nlopt(p)); }},
      {problem, "sweep", 1, reference,
       [=]() { return outcome_of(p, libopt::stage_mass::solve_sweep(p).solution); }},
  };
}

}  // namespace

std::vector<Case> staging_cases(bool quick) {
  std::vector<Case> cases;
  for (const libopt::stage_mass::StagingDesign& d : libopt::stage_mass::tewari_designs()) {
    // --quick: the three-stage design only (it has an active bound, λ_1 = 1).
    if (quick && d.name != "tewari_8_6") continue;
    for (Case& c : design_cases(d)) cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace bench
