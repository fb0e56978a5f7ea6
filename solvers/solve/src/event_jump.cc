#include "event_jump.h"

#include <Eigen/Dense>

#include "libopt/scaling.h"

namespace libopt {

bool solve_event_jump(const OcpProblem& problem, int e, double t, const Eigen::VectorXd& x_minus,
                      Eigen::VectorXd* x_plus, std::string* why) {
  const ScaledEvent ev(problem, e);
  const Eigen::VectorXd sm = x_minus.cwiseQuotient(problem.state_scale(e - 1));
  const Eigen::VectorXd D = problem.state_scale(e);
  Eigen::VectorXd sp = x_plus->cwiseQuotient(D);
  const int nm = ev.num_minus(), np = ev.num_plus();
  EventEvaluation out;
  double previous = INFINITY;
  for (int it = 0; it < 50; ++it) {
    ev.evaluate(t / problem.time_scale(), sm, sp, DerivativeOrder::kFirst, 1.0, nullptr, &out);
    if (!out.finite) {
      *why = "the event's constraints are NaN/Inf at the re-simulated state";
      return false;
    }
    const Eigen::MatrixXd A = out.dpsi.middleCols(1 + nm, np);
    // Only the part of ψ that x⁺ can change.
    const Eigen::VectorXd step = A.completeOrthogonalDecomposition().solve(out.psi);
    const double size = step.lpNorm<Eigen::Infinity>();
    sp -= step;
    if (!(size <= previous) && it > 5) break;  // no longer contracting: linear rows are done
    previous = size;
    if (size <= 1e-14 * (1.0 + sp.lpNorm<Eigen::Infinity>())) break;
  }
  *x_plus = sp.cwiseProduct(D);
  if (!x_plus->allFinite()) {
    *why = "no state after the jump satisfies the event's constraints";
    return false;
  }
  return true;
}

}  // namespace libopt
