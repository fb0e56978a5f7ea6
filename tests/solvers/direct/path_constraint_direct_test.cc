// State-constrained arcs on the direct path: corner-aware mesh refinement
// and the node-only enforcement of pure state constraints, on Bryson and
// Denham's state-constrained double integrator (Bryson & Ho, §3.11), and
// the minimum-peak-violation form (libopt::relax_path_constraints).
//
//   x' = v, v' = u, L = u²/2, t ∈ [0, 1], x(0) = 0, v(0) = 1,
//   x(1) = 0, v(1) = −1, path constraint x ≤ l.
//
// For l ≤ 1/6 the optimum rides the boundary x = l (u = 0) on
// [3l, 1 − 3l]; off it u = −(2/3l)(1 − t/3l) (mirrored after the arc) and
// J = 4/(9l). The constraint is of second order: u is continuous at the
// junctions, its slope jumps (a corner no polynomial piece resolves).
#include <catch2/catch.hpp>

#include <cmath>

#include "double_integrator.h"
#include "libopt/relaxation.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

// The double integrator with g = (x − l) / l ≤ 0 or, with `on_velocity`,
// g = v − l ≤ 0.
struct BoundedIntegrator : testing::DoubleIntegrator {
  double l = 1.0 / 9.0;
  bool on_velocity = false;
  int num_path_constraints() const { return 1; }
  template <class T>
  void path_constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& g) const {
    g(0) = on_velocity ? x(1) - l : (x(0) - l) / l;
  }
};

struct Ends {
  double v = 1.0;
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    const Vec<T>& x = xp.size() ? xp : xm;
    psi(0) = x(0);
    psi(1) = x(1) - v;
  }
};

OcpProblem bryson_denham(double l, bool on_velocity = false) {
  OcpProblem ocp;
  ocp.add_phase(make_phase(BoundedIntegrator{{}, l, on_velocity}), {});
  ocp.set_event(0, make_event(Ends{1.0}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(Ends{-1.0}), EventTime::fixed(1.0));
  return ocp;
}

double max_abs_control_on(const DirectResult& r, double t0, double t1) {
  double worst = 0.0;
  const DirectPhaseTrajectory& p = r.phases[0];
  for (Eigen::Index i = 0; i < p.t.size(); ++i)
    if (p.t(i) >= t0 && p.t(i) <= t1) worst = std::max(worst, std::abs(p.u(0, i)));
  return worst;
}

}  // namespace

TEST_CASE("direct: corner-aware refinement resolves Bryson-Denham's constrained arc") {
  const double l = 1.0 / 9.0;  // arc on [1/3, 2/3], J = 4
  const OcpProblem ocp = bryson_denham(l);
  DirectOptions o;
  o.nodes = 11;
  SECTION("at every point (default)") {}
  SECTION("at the nodes only") { o.state_constraints_at_nodes = true; }
  const DirectResult r = solve_direct(ocp, nullptr, o);
  INFO(r.summary.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK(r.summary.mesh_converged);
  CHECK(r.summary.node_only_path_constraints == (o.state_constraints_at_nodes ? 1 : 0));
  CHECK(r.summary.junction_intervals >= 2);  // both junctions bracketed
  CHECK(r.summary.objective == Approx(4.0 / (9.0 * l)).margin(1e-5));
  // No ringing on the arc: u = 0 there (the exact solution).
  CHECK(max_abs_control_on(r, 3 * l + 0.02, 1 - 3 * l - 0.02) < 1e-3);
  // The mesh is fine at the junctions t = 3l, 1 − 3l and coarse elsewhere.
  const Eigen::VectorXd& tn = r.phases[0].node_tau;
  double at_junction = 1.0, widest = 0.0;
  for (Eigen::Index j = 0; j + 1 < tn.size(); ++j) {
    const double h = tn(j + 1) - tn(j);
    widest = std::max(widest, h);
    for (double tj : {3 * l, 1 - 3 * l})
      if (tn(j) <= tj && tj <= tn(j + 1)) at_junction = std::min(at_junction, h);
  }
  // Within twice the resolution: the second-order arc is entered with
  // x − l ∝ (t − 3l)³, so activity (g ≥ −1e-6) is detected a little ahead
  // of the exact junction, and the bracketing interval can be its neighbour.
  CHECK(at_junction <= 2 * o.corner_resolution);
  CHECK(widest >= 0.05);
  WARN("Bryson-Denham l = 1/9 (node-only " << o.state_constraints_at_nodes << "): J = " << r.summary.objective << ", " << r.summary.mesh_nodes << " nodes, "
                                     << r.summary.refinements << " refinements, "
                                     << r.summary.junction_intervals << " junction intervals, corner estimate "
                                     << r.summary.corner_error_estimate << ", " << r.summary.wall_time_s << " s");
}

TEST_CASE("direct: refinement stops at its budgets with kMeshLimit") {
  const OcpProblem ocp = bryson_denham(1.0 / 9.0);
  DirectOptions o;
  o.nodes = 11;
  o.max_refinements = 1;
  const DirectResult r = solve_direct(ocp, nullptr, o);
  INFO(r.summary.full_report());
  CHECK(r.status == Status::kMeshLimit);
  CHECK(r.summary.refinements == 1);
  CHECK_FALSE(r.phases.empty());  // the last mesh's solution is returned
  o.max_refinements = 10;
  o.max_nodes = 15;
  const DirectResult n = solve_direct(ocp, nullptr, o);
  CHECK(n.status == Status::kMeshLimit);
  CHECK(n.summary.message.find("max_nodes") != std::string::npos);
}

TEST_CASE("relax_path_constraints: the smallest peak violation of an unmeetable bound") {
  // v ≤ 1/2 cannot hold: v(0) = 1. The smallest peak of v − 1/2 is 1/2, at
  // t = 0, and the unconstrained optimum (u = −2, v = 1 − 2t, J = 2) meets
  // v ≤ 1 everywhere: the relaxed optimum is it, with s = 1/2.
  const OcpProblem hard = bryson_denham(0.5, true);
  DirectOptions o;
  o.nodes = 11;
  o.mesh_refinement = false;
  o.max_iterations = 200;
  const DirectResult infeasible = solve_direct(hard, nullptr, o);
  CHECK(infeasible.status != Status::kConverged);

  int s = -1;
  const OcpProblem relaxed = relax_path_constraints(hard, 1e-4, &s);
  REQUIRE(s == relaxed.num_parameters() - 1);
  REQUIRE(relaxed.free_parameters() == std::vector<int>{s});
  const DirectResult r = solve_direct(relaxed, nullptr, o);
  INFO(r.summary.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK(r.free_parameters(0) == Approx(0.5).margin(1e-7));
  // J' = J + s · cost_scale / w.
  CHECK(r.summary.objective - r.free_parameters(0) / 1e-4 == Approx(2.0).margin(1e-6));

  // A bound that can be met: s = 0 and the constrained optimum (J = 4).
  const DirectResult met = solve_direct(relax_path_constraints(bryson_denham(1.0 / 9.0), 1e-4), nullptr, {});
  INFO(met.summary.full_report());
  REQUIRE(met.status == Status::kConverged);
  CHECK(met.free_parameters(0) == Approx(0.0).margin(1e-7));
  // J = J' − s/w (s at the interior-point tolerance, amplified by 1/w).
  CHECK(met.summary.objective - met.free_parameters(0) / 1e-4 == Approx(4.0).margin(1e-4));

  CHECK_THROWS_AS(relax_path_constraints(testing::make_double_integrator({1, 0}, {1, 1})), std::invalid_argument);
  CHECK_THROWS_AS(relax_path_constraints(hard, 0.0), std::invalid_argument);
}
