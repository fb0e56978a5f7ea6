#include "solver_outcomes.h"

#include <algorithm>
#include <cmath>

namespace bench {

using libopt::Status;

namespace {

std::int64_t sum(std::int64_t a, std::int64_t b) {
  if (a == kNotCounted) return b;
  if (b == kNotCounted) return a;
  return a + b;
}

// As sum, for times (NaN: not measured).
double time_sum(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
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
  o.evaluation_s = r.summary.evaluation_time_s;
  o.ipopt_s = r.summary.ipopt_time_s;
  o.mesh_s = r.summary.mesh_time_s;
  return o;
}

Outcome outcome_of(const libopt::SolveResult& r) {
  Outcome o;
  o.converged = r.status == Status::kConverged;
  o.message = r.message;
  o.iterations = r.iterations();
  if (const libopt::VerificationCheck* e = r.verification.find("event_residual")) o.max_residual = e->value;
  o.function_evaluations = r.function_evaluations();
  o.jacobian_evaluations = r.jacobian_evaluations();
  if (r.hessian_evaluations() > 0) o.hessian_evaluations = r.hessian_evaluations();
  for (const libopt::SolveStep& s : r.steps) {
    if (s.method.rfind("direct", 0) != 0) continue;
    o.evaluation_s = time_sum(o.evaluation_s, s.evaluation_time_s);
    o.ipopt_s = time_sum(o.ipopt_s, s.ipopt_time_s);
    o.mesh_s = time_sum(o.mesh_s, s.mesh_time_s);
  }
  return o;
}

Outcome handoff(const Outcome& first, const Outcome& second) {
  Outcome o = second;
  o.iterations = sum(first.iterations, second.iterations);
  o.function_evaluations = sum(first.function_evaluations, second.function_evaluations);
  o.jacobian_evaluations = sum(first.jacobian_evaluations, second.jacobian_evaluations);
  o.hessian_evaluations = sum(first.hessian_evaluations, second.hessian_evaluations);
  o.evaluation_s = time_sum(first.evaluation_s, second.evaluation_s);
  o.ipopt_s = time_sum(first.ipopt_s, second.ipopt_s);
  o.mesh_s = time_sum(first.mesh_s, second.mesh_s);
  return o;
}

}  // namespace bench
