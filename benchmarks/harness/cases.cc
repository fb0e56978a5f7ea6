#include "cases.h"

#include <cmath>

#include "ascent_solver.h"
#include "libopt/indirect.h"
#include "libopt/problems/lqr/finite_horizon.h"
#include "libopt/problems/lqr/rendezvous.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/shooting.h"

namespace bench {

using namespace libopt;

namespace {

MpbvpSolution orbit_guess(const IndirectMpbvp& bvp) {
  PhaseGuess g;
  static_cast<StateGuess&>(g) = orbit_raising::spiral_state_guess();
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  return bvp.make_guess({g});
}

Outcome from_collocation(const IndirectMpbvp& bvp, const CollocationResult& r, double objective) {
  (void)bvp;
  return {r.summary.status == Status::kConverged, r.summary.newton_iterations, objective,
          r.summary.boundary_residual};
}

double final_state(const MpbvpSolution& s, const IndirectMpbvp& bvp, int i) {
  const OcpTrajectory tr = bvp.trajectory(s);
  const auto& p = tr.phases.back();
  return p.x(i, p.x.cols() - 1);
}

Case orbit(const std::string& method, int threads, int segments) {
  return {"orbit_transfer", method, threads, [=]() {
            IndirectMpbvp bvp(orbit_raising::make_problem());
            if (method == "direct") {
              const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
              const DirectResult r = solve_direct(bvp.problem(), &guess, DirectOptions());
              const auto& x = r.phases.back().x;
              return Outcome{r.status == Status::kConverged, r.summary.iterations, x(0, x.cols() - 1),
                             r.summary.constraint_violation};
            }
            if (method == "collocation") {
              CollocationOptions o;
              o.residual_tolerance = 1e-8;
              const CollocationResult r = solve_collocation(bvp, orbit_guess(bvp), o);
              return from_collocation(bvp, r, final_state(r.solution, bvp, 0));
            }
            ShootingOptions o;
            o.segments_per_phase = segments;
            o.threads = threads;
            const ShootingResult r = solve_shooting(bvp, orbit_guess(bvp), o);
            return Outcome{r.summary.status == Status::kConverged, r.summary.iterations,
                           final_state(r.solution, bvp, 0),
                           std::max(r.summary.boundary_residual, r.summary.matching_residual)};
          }};
}

Case vls(const std::string& method, int threads) {
  return {"vls_thesis", method, threads, [=]() {
            vls_ascent::SolveOptions o;
            o.method = method;
            o.threads = threads;
            const vls_ascent::AscentResult r =
                vls_ascent::solve_ascent(vls::named_configuration("thesis"), o);
            Outcome out;
            out.converged = r.status == Status::kConverged;
            out.iterations = r.iterations;
            out.max_residual = r.verification.boundary_residual_max;
            if (!r.trajectory.phases.empty()) {
              const auto& p = r.trajectory.phases.back();
              out.objective = p.x(4, p.x.cols() - 1);
            }
            return out;
          }};
}

Case finite_horizon_lq() {
  return {"finite_horizon_lq", "collocation", 1, []() {
            const lqr::LinearModel m = lqr::model(lqr::Subsystem::kRvbar, lqr::OrbitParameters());
            const lqr::Weights w = lqr::variant_weights(lqr::Subsystem::kRvbar, lqr::WeightFamily::kOriginal, 0, {});
            const Eigen::VectorXd x0 = lqr::InitialStates().vbar;
            IndirectMpbvp bvp(lqr::make_finite_horizon_problem(m.A, m.B, w.Q, w.R, x0, 3000.0));
            PhaseGuess g;
            g.tau = Eigen::VectorXd::LinSpaced(41, 0.0, 1.0);
            g.x.resize(4, 41);
            for (int j = 0; j < 41; ++j) g.x.col(j) = x0 * std::exp(-10.0 * g.tau(j));
            CollocationOptions o;
            o.residual_tolerance = 1e-8;
            const CollocationResult r = solve_collocation(bvp, bvp.make_guess({g}), o);
            // Objective: the cost ½ x0ᵀ λ(0) (= ½ x0ᵀ S x0 over a long horizon).
            const OcpTrajectory tr = bvp.trajectory(r.solution);
            return from_collocation(bvp, r, 0.5 * x0.dot(tr.phases[0].lambda.col(0)));
          }};
}

}  // namespace

std::vector<Case> all_cases(const std::vector<int>& threads, bool quick) {
  std::vector<Case> cases;
  cases.push_back(orbit("collocation", 1, 0));
  cases.push_back(orbit("direct", 1, 0));
  for (int t : threads) cases.push_back(orbit("shooting", t, quick ? 4 : 16));
  if (!quick) {
    cases.push_back(finite_horizon_lq());
    cases.push_back(vls("collocation", 1));
    cases.push_back(vls("direct", 1));
    cases.push_back(vls("direct+indirect", 1));
    for (int t : threads) cases.push_back(vls("shooting", t));
  }
  return cases;
}

}  // namespace bench
