#include "nlopt_staging.h"

#include "libopt/problems/stage_mass/optimality.h"

namespace stage_mass_driver {
namespace {

using libopt::Status;
using libopt::stage_mass::StagingNlp;

libopt::NloptProblem to_nlopt(const StagingNlp& nlp) {
  libopt::NloptProblem p;
  p.objective = [&nlp](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return nlp.objective(x, g); };
  p.equalities.push_back({"delta_v",
                          [&nlp](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
                            return nlp.delta_v_constraint(x, g);
                          },
                          1e-13});
  p.lower = nlp.lower_bounds();
  p.upper = nlp.upper_bounds();
  return p;
}

}  // namespace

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
  libopt::stage_mass::StagingSolution& s = r.solution;
  const auto check = libopt::stage_mass::check_staging_problem(problem);
  s.max_delta_v_mps = check.max_delta_v_mps;
  if (!check.ok()) {
    s.status = check.status;
    s.message = check.message;
    return r;
  }
  const StagingNlp full(problem);
  const libopt::NloptResult a = libopt::nlopt_minimize(to_nlopt(full), full.initial_guess(), options);
  r.full = a.summary;
  s.evaluations = a.summary.evaluations;
  if (!a.summary.usable()) {
    s.status = a.summary.status;
    s.message = "full problem: " + a.summary.brief_report() + ": " + a.summary.message;
    return r;
  }
  r.full_lambda = full.full_lambda(a.x);
  std::vector<int> active;
  for (std::size_t k = 0; k < r.full_lambda.size(); ++k) {
    if (r.full_lambda[k] >= 1 - bound_tolerance) active.push_back(static_cast<int>(k));
    if (r.full_lambda[k] <= 10 * StagingNlp::kLowerBound) {
      s.status = Status::kSolverFailure;
      s.message = "stage " + std::to_string(k) + " ended on the lower bound lambda -> 0";
      return r;
    }
  }
  Eigen::VectorXd x = a.x;
  if (!active.empty()) {
    const StagingNlp reduced(problem, active);
    const libopt::NloptResult b = libopt::nlopt_minimize(to_nlopt(reduced), reduced.initial_guess(), options);
    r.reduced = b.summary;
    s.evaluations += b.summary.evaluations;
    if (!b.summary.usable()) {
      s.status = b.summary.status;
      s.message = "reduced problem: " + b.summary.brief_report() + ": " + b.summary.message;
      return r;
    }
    x = b.x;
    s.lambda = reduced.full_lambda(x);
  } else {
    s.lambda = r.full_lambda;
  }
  s.active_bounds = active;
  s.reduced_lambda.assign(x.data(), x.data() + x.size());
  s.lambda_T = 1;
  for (double l : s.lambda) s.lambda_T *= l;
  libopt::stage_mass::OptimalityTolerances tol;
  tol.delta_v_relative = 1e-10;
  tol.stationarity = 1e-6;
  const auto kkt = libopt::stage_mass::check_optimality(problem, s.lambda, tol);
  if (kkt.satisfied) {
    s.status = Status::kConverged;
  } else {
    s.status = Status::kUnverified;
    s.message = "optimality check failed: " + kkt.message;
  }
  return r;
}

}  // namespace stage_mass_driver
