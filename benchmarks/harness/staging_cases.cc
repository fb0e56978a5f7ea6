// Stage-mass optimisation (Tewari 8.5, 8.6): the Lagrange closed form (the
// reference), Tewari's sweep, and the staging NLP through NLopt, as the
// stage_mass driver runs them.
#include <cmath>

#include "cases.h"
#include "libopt/problems/stage_mass/lagrange.h"
#include "libopt/problems/stage_mass/sweep.h"
#include "stage_mass/cases.h"  // the driver's designs and NLopt staging (not this harness's cases.h)

namespace bench {

using libopt::stage_mass::StagingProblem;
using libopt::stage_mass::StagingSolution;

namespace {

// The objective is the total payload ratio λ_T (maximised); the residual
// the relative miss of the Δv equation, the problem's one constraint.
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

std::vector<Case> design_cases(const stage_mass_driver::DesignCase& d) {
  const std::string problem = "stage_mass_" + d.name;
  const std::string reference = problem + "/lagrange";
  const StagingProblem p = d.problem;
  return {
      {problem, "lagrange", 1, reference,
       [=]() { return outcome_of(p, libopt::stage_mass::solve_lagrange(p).solution); }},
      {problem, "nlopt", 1, reference,
       [=]() {
         return outcome_of(p, stage_mass_driver::solve_nlopt_staging(
                                  p, stage_mass_driver::default_staging_nlopt_options())
                                  .solution);
       }},
      {problem, "sweep", 1, reference,
       [=]() { return outcome_of(p, libopt::stage_mass::solve_sweep(p).solution); }},
  };
}

}  // namespace

std::vector<Case> staging_cases(bool quick) {
  std::vector<Case> cases;
  for (const stage_mass_driver::DesignCase& d : stage_mass_driver::default_designs()) {
    // --quick: the three-stage design only (it has an active bound, λ_1 = 1).
    if (quick && d.name != "tewari_8_6") continue;
    for (Case& c : design_cases(d)) cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace bench
