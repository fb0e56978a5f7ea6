#include "libopt/problems/stage_mass/lagrange.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "libopt/problems/stage_mass/optimality.h"
#include "libopt/problems/stage_mass/rocket_equation.h"
#include "libopt/problems/stage_mass/scalar_root.h"

namespace libopt {
namespace stage_mass {
namespace {

// λ_k at t = 1/μ from the stage's stationarity condition (bounds ignored).
double interior_lambda(double sigma, double ve, double t) {
  return sigma * t / ((1 - sigma) * (ve - t));
}

// The λ that maximises the stage's Lagrangian term over (0, 1] at t: the
// interior value clamped to the bound (the term is concave in ln λ).
double bounded_lambda(double sigma, double ve, double t) {
  return t >= (1 - sigma) * ve ? 1.0 : interior_lambda(sigma, ve, t);
}

StationaryPoint make_point(const StagingProblem& p, double t, bool bounded) {
  StationaryPoint s;
  s.t_mps = t;
  s.lambda_T = 1;
  s.feasible = true;
  for (std::size_t k = 0; k < p.stages(); ++k) {
    const double sigma = p.structural_ratio[k], ve = p.exhaust_velocity_mps[k];
    const double l = bounded ? bounded_lambda(sigma, ve, t) : interior_lambda(sigma, ve, t);
    s.lambda.push_back(l);
    s.lambda_T *= l;
    s.feasible = s.feasible && l <= 1.0;
  }
  return s;
}

// Root in t of the Δv equation with λ_k(t); increasing in t from
// Δv − Δv_max < 0 at t = 0.
double solve_for_t(const StagingProblem& p, bool bounded, double upper, int* evaluations) {
  auto residual = [&](double t) {
    std::vector<double> lambda = make_point(p, t, bounded).lambda;
    return p.delta_v_mps - delta_v_from_ratios(p.exhaust_velocity_mps, p.structural_ratio, lambda);
  };
  const RootResult root = brent_root(residual, 0.0, upper);
  if (evaluations) *evaluations += root.evaluations;
  if (!root.converged) {
    throw std::logic_error("Lagrange: the scalar equation in t = 1/mu did not converge");
  }
  return root.x;
}

double min_exhaust_velocity(const StagingProblem& p) {
  return *std::min_element(p.exhaust_velocity_mps.begin(), p.exhaust_velocity_mps.end());
}

StationaryPoint stationary_point(const StagingProblem& p, int* evaluations) {
  // λ_k → ∞ as t → min v_e: the residual is −∞ there; stop just short of it.
  const double upper = min_exhaust_velocity(p) * (1 - 1e-15);
  return make_point(p, solve_for_t(p, false, upper, evaluations), false);
}

}  // namespace

StationaryPoint lagrange_stationary_point(const StagingProblem& problem) {
  const ProblemCheck check = check_staging_problem(problem);
  if (!check.ok()) throw std::invalid_argument(check.message);
  return stationary_point(problem, nullptr);
}

LagrangeResult solve_lagrange(const StagingProblem& problem) {
  LagrangeResult r;
  const ProblemCheck check = check_staging_problem(problem);
  r.solution.max_delta_v_mps = check.max_delta_v_mps;
  if (!check.ok()) {
    r.solution.status = check.status;
    r.solution.message = check.message;
    return r;
  }
  int evaluations = 0;
  r.interior = stationary_point(problem, &evaluations);

  // Bounded: every stage is clamped at 1 for t ≥ (1 − σ_k) v_e,k, so at the
  // largest such t the residual is Δv > 0, and at t = 0 it is < 0.
  double upper = 0;
  for (std::size_t k = 0; k < problem.stages(); ++k) {
    upper = std::max(upper, (1 - problem.structural_ratio[k]) * problem.exhaust_velocity_mps[k]);
  }
  const StationaryPoint bounded = make_point(problem, solve_for_t(problem, true, upper, &evaluations), true);
  std::vector<int> active;
  for (std::size_t k = 0; k < problem.stages(); ++k) {
    if (bounded.lambda[k] == 1.0) active.push_back(static_cast<int>(k));
  }
  // The reduced problem, solved by the interior formula alone: it must be
  // feasible and reproduce the bounded point.
  if (active.empty()) {
    r.reduced = r.interior;
  } else {
    r.reduced = stationary_point(reduced_problem(problem, active), &evaluations);
  }
  StagingSolution& s = r.solution;
  s.active_bounds = active;
  s.reduced_lambda = r.reduced.lambda;
  s.lambda = expand_lambda(r.reduced.lambda, active, problem.stages());
  s.lambda_T = r.reduced.lambda_T;
  s.evaluations = evaluations;
  const OptimalityReport kkt = check_optimality(problem, s.lambda);
  if (!r.reduced.feasible) {
    s.status = Status::kUnverified;
    s.message = "the reduced problem's stationary point still has a payload ratio above 1";
  } else if (!kkt.satisfied) {
    s.status = Status::kUnverified;
    s.message = "optimality check failed: " + kkt.message;
  } else {
    s.status = Status::kConverged;
  }
  return r;
}

}  // namespace stage_mass
}  // namespace libopt
