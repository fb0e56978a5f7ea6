// Linear-quadratic problems on the RV-bar rendezvous model (original
// weights, V-bar initial state): the finite-horizon LQ through the generic
// layer by collocation (the reference) and by direct Ipopt, and the
// steady-state LQR design by the Riccati solver, whose cost ½ x0ᵀ S x0 is
// the infinite-horizon limit of the same problem.
#include <cmath>

#include "cases.h"
#include "libopt/indirect.h"
#include "libopt/problems/lqr/finite_horizon.h"
#include "libopt/problems/lqr/rendezvous.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/riccati.h"
#include "solver_outcomes.h"

namespace bench {

using namespace libopt;

namespace {

constexpr const char* kProblem = "finite_horizon_lq";
const std::string kReference = std::string(kProblem) + "/collocation";
constexpr double kHorizonS = 3000.0;

struct LqData {
  Eigen::MatrixXd A, B, Q, R;
  Eigen::VectorXd x0;
};

LqData rvbar_vbar() {
  const lqr::LinearModel m = lqr::model(lqr::Subsystem::kRvbar, lqr::OrbitParameters());
  const lqr::Weights w =
      lqr::variant_weights(lqr::Subsystem::kRvbar, lqr::WeightFamily::kOriginal, 0, {});
  return {m.A, m.B, w.Q, w.R, lqr::InitialStates().vbar};
}

OcpProblem finite_horizon(const LqData& d) {
  return lqr::make_finite_horizon_problem(d.A, d.B, d.Q, d.R, d.x0, kHorizonS);
}

// States decaying from x0 (no costates): the same cold start for both paths.
StateGuess decaying_states(const Eigen::VectorXd& x0) {
  StateGuess g;
  g.tau = Eigen::VectorXd::LinSpaced(41, 0.0, 1.0);
  g.x.resize(x0.size(), g.tau.size());
  for (Eigen::Index j = 0; j < g.tau.size(); ++j) g.x.col(j) = x0 * std::exp(-10.0 * g.tau(j));
  return g;
}

Outcome collocation() {
  const LqData d = rvbar_vbar();
  IndirectMpbvp bvp(finite_horizon(d));
  PhaseGuess g;
  static_cast<StateGuess&>(g) = decaying_states(d.x0);
  CollocationOptions o;
  o.residual_tolerance = 1e-8;
  const CollocationResult r = solve_collocation(bvp, bvp.make_guess({g}), o);
  // J = ½ x0ᵀ P(0) x0 and λ(0) = P(0) x0 for the finite-horizon LQ.
  const OcpTrajectory tr = bvp.trajectory(r.solution);
  return outcome_of(r, 0.5 * d.x0.dot(tr.phases[0].lambda.col(0)));
}

Outcome direct() {
  const LqData d = rvbar_vbar();
  const std::vector<StateGuess> guess = {decaying_states(d.x0)};
  const DirectResult r = solve_direct(finite_horizon(d), &guess, direct_options());
  return outcome_of(r, r.summary.objective);  // J itself: a minimised cost, no sign flip
}

Outcome riccati() {
  const LqData d = rvbar_vbar();
  const CareResult care = solve_care(d.A, d.B, d.Q, d.R);
  Outcome o;
  o.converged = care.usable();
  o.message = care.message;
  // solve_care's cost is ∫ (xᵀQx + uᵀRu) dt = x0ᵀ S x0; the finite-horizon
  // statement weights it by ½.
  o.objective = 0.5 * d.x0.dot(care.S * d.x0);
  o.max_residual = care.relative_residual;
  return o;
}

}  // namespace

std::vector<Case> lq_cases(bool quick) {
  std::vector<Case> cases;
  if (!quick) {
    cases.push_back({kProblem, "collocation", 1, kReference, collocation});
    cases.push_back({kProblem, "direct", 1, kReference, direct});
  }
  // Compared with the finite-horizon optimum (when that ran): the
  // difference is the tail of the cost beyond the horizon plus solver error.
  cases.push_back({"lqr_steady_state", "riccati", 1, kReference, riccati});
  return cases;
}

}  // namespace bench
