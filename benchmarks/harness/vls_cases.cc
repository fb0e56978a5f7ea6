// VLS ascent, thesis configuration from a cold start, through the
// vls_ascent driver's strategy (solve_ascent): collocation (the reference),
// direct Ipopt, direct → indirect handoff, and multiple shooting per
// thread count (started from the collocation solution, so its time and
// counts include that serial solve).
#include "ascent_solver.h"
#include "cases.h"

namespace bench {

namespace {

constexpr const char* kProblem = "vls_thesis";
const std::string kReference = std::string(kProblem) + "/collocation";

Outcome ascent(const std::string& method, int threads) {
  vls_ascent::SolveOptions o;
  o.method = method;
  o.threads = threads;
  const vls_ascent::AscentResult r = vls_ascent::solve_ascent(libopt::vls::named_configuration("thesis"), o);
  Outcome out;
  out.converged = r.status == libopt::Status::kConverged;
  out.message = r.message;
  out.iterations = r.iterations;
  out.max_residual = r.verification.boundary_residual_max;
  // Summed over every solve of the call (AscentResult::Evaluations); the
  // Hessian count is Ipopt's, so it exists for the direct methods only.
  out.function_evaluations = r.evaluations.rhs;
  out.jacobian_evaluations = r.evaluations.jacobian;
  if (method == "direct" || method == "direct+indirect") out.hessian_evaluations = r.evaluations.hessian;
  if (!r.trajectory.phases.empty()) {
    const auto& p = r.trajectory.phases.back();
    out.objective = p.x(4, p.x.cols() - 1);  // final mass, kg
  }
  return out;
}

}  // namespace

std::vector<Case> vls_cases(const std::vector<int>& threads) {
  std::vector<Case> cases;
  for (const char* method : {"collocation", "direct", "direct+indirect"})
    cases.push_back({kProblem, method, 1, kReference, [=]() { return ascent(method, 1); }});
  for (int t : threads)
    cases.push_back({kProblem, "shooting", t, kReference, [=]() { return ascent("shooting", t); }});
  return cases;
}

}  // namespace bench
