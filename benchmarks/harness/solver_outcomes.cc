#include "solver_outcomes.h"

#include <algorithm>

namespace bench {

using libopt::Status;

namespace {

std::int64_t sum(std::int64_t a, std::int64_t b) {
  if (a == kNotCounted) return b;
  if (b == kNotCounted) return a;
  return a + b;
}

}  // namespace

Outcome outcome_of(const libopt::CollocationResult& r, double objective) {
  Outcome o;
  o.converged = r.summary.status == Status::kConverged;
  o.message = r.summary.message;
  o.iterations = r.summary.newton_iterations;
  o.objective = objective;
  o.max_residual = r.summary.boundary_residual;
  o.function_evaluations = r.summary.rhs_evaluations;
  o.jacobian_evaluations = r.summary.jacobian_evaluations;
  return o;
}

Outcome outcome_of(const libopt::ShootingResult& r, double objective) {
  Outcome o;
  o.converged = r.summary.status == Status::kConverged;
  o.message = r.summary.message;
  o.iterations = r.summary.iterations;
  o.objective = objective;
  o.max_residual = std::max(r.summary.boundary_residual, r.summary.matching_residual);
  o.function_evaluations = r.summary.rhs_evaluations;
  o.jacobian_evaluations = r.summary.jacobian_evaluations;
  return o;
}

Outcome outcome_of(const libopt::DirectResult& r, double objective) {
  Outcome o;
  o.converged = r.status == Status::kConverged;
  o.message = r.summary.message;
  o.iterations = r.summary.iterations;
  o.objective = objective;
  o.max_residual = r.summary.constraint_violation;
  o.function_evaluations = r.summary.constraint_evaluations;
  o.jacobian_evaluations = r.summary.jacobian_evaluations;
  o.hessian_evaluations = r.summary.hessian_evaluations;
  return o;
}

Outcome handoff(const Outcome& first, const Outcome& second) {
  Outcome o = second;
  o.iterations = sum(first.iterations, second.iterations);
  o.function_evaluations = sum(first.function_evaluations, second.function_evaluations);
  o.jacobian_evaluations = sum(first.jacobian_evaluations, second.jacobian_evaluations);
  o.hessian_evaluations = sum(first.hessian_evaluations, second.hessian_evaluations);
  return o;
}

}  // namespace bench
