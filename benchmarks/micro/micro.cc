// Micro-benchmarks of the hot paths (Google Benchmark). Run:
//   build/benchmarks/micro/libopt_micro_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include "collocation_system.h"  // the solver's private equations: one Newton step
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/sparse_lu.h"

namespace {

using namespace libopt;

struct VlsPoint {
  OcpProblem ocp = vls::make_problem(vls::named_configuration("thesis"));
  Eigen::VectorXd x = (Eigen::VectorXd(5) << 6.40e6, 0.01, 450.0, 900.0, 3.5e4).finished();
  Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 1.2);
  PhaseWeights w{1.0, (Eigen::VectorXd(5) << -2e-3, 0.0, -0.9, -1.3, 2e-4).finished(), {}};
};

// One evaluation of the VLS stage-1 phase at a mid-flight point.
void evaluate_vls_phase(benchmark::State& state, DerivativeOrder order, PhaseVariables vars) {
  VlsPoint p;
  PhaseEvaluation e;
  const PhaseWeights* w = order == DerivativeOrder::kSecond ? &p.w : nullptr;
  for (auto _ : state) {
    p.ocp.phase(0).evaluate(30.0, p.x, p.u, Eigen::VectorXd(), order, vars, w, &e);
    benchmark::DoNotOptimize(e.f.data());
    benchmark::DoNotOptimize(e.hessian.data());
  }
}

void VlsDynamicsValue(benchmark::State& state) {
  evaluate_vls_phase(state, DerivativeOrder::kValue, PhaseVariables::kAll);
}
BENCHMARK(VlsDynamicsValue);

void VlsJacobianBlock(benchmark::State& state) {
  evaluate_vls_phase(state, DerivativeOrder::kFirst, PhaseVariables::kAll);
}
BENCHMARK(VlsJacobianBlock);

void VlsHessianBlock(benchmark::State& state) {
  evaluate_vls_phase(state, DerivativeOrder::kSecond, PhaseVariables::kAll);
}
BENCHMARK(VlsHessianBlock);

// One step of the control solve: H̃ and its first two derivatives in u only.
void VlsControlHessian(benchmark::State& state) {
  evaluate_vls_phase(state, DerivativeOrder::kSecond, PhaseVariables::kControls);
}
BENCHMARK(VlsControlHessian);

void VlsControlSolve(benchmark::State& state) {
  VlsPoint p;
  IndirectMpbvp bvp(p.ocp);
  const Eigen::VectorXd xs = p.x.cwiseQuotient(p.ocp.state_scale(0));
  const Eigen::VectorXd l = (Eigen::VectorXd(5) << -1.0, 0.0, -1.0, -1.0, 0.0).finished();
  for (auto _ : state) {
    const ControlSolution c = bvp.solve_control(0, 0.3, xs, l);
    benchmark::DoNotOptimize(c.u.data());
  }
}
BENCHMARK(VlsControlSolve);

// One right-hand side of the generated MPBVP in stage 1, with or without
// its Jacobians (without: the residual-only evaluation of line searches and
// defect estimates, i.e. the control solve plus one value of the dynamics).
void vls_mpbvp_rhs(benchmark::State& state, bool jacobians) {
  VlsPoint p;
  IndirectMpbvp bvp(p.ocp);
  Eigen::VectorXd y(10);
  y << p.x.cwiseQuotient(p.ocp.state_scale(0)), -1.0, 0.0, -1.0, -1.0, 0.0;
  Eigen::VectorXd P = Eigen::VectorXd::Zero(bvp.num_parameters());
  P(0) = 0.63;
  P(1) = 1.25;
  P(2) = 3.2;
  Eigen::VectorXd F;
  Eigen::MatrixXd J, Jp;
  std::string error;
  for (auto _ : state) {
    bvp.rhs(0, 0.5, y, P, F, jacobians ? &J : nullptr, jacobians ? &Jp : nullptr, &error);
    benchmark::DoNotOptimize(F.data());
  }
}

void VlsMpbvpRhsWithJacobians(benchmark::State& state) { vls_mpbvp_rhs(state, true); }
BENCHMARK(VlsMpbvpRhsWithJacobians);

void VlsMpbvpRhsValue(benchmark::State& state) { vls_mpbvp_rhs(state, false); }
BENCHMARK(VlsMpbvpRhsValue);

// One Newton step of the VLS collocation solve on its converged mesh (437
// points at the driver's defect 1e-6): the sparse Jacobian of the
// collocation equations, its KLU factorisation and the correction.
void VlsCollocationNewtonStep(benchmark::State& state) {
  const vls::Configuration c = vls::named_configuration("thesis");
  IndirectMpbvp bvp(vls::make_problem(c));
  std::vector<PhaseGuess> guesses;
  for (const StateGuess& s : vls::initial_state_guess(c, bvp.problem(), 11)) {
    PhaseGuess g;
    static_cast<StateGuess&>(g) = s;
    g.lambda = (Eigen::VectorXd(5) << -1.0, 0.0, -1.0, -1.0, 0.0).finished();
    guesses.push_back(g);
  }
  CollocationOptions options;
  options.residual_tolerance = 1e-6;
  const CollocationResult solved = solve_collocation(bvp, bvp.make_guess(guesses), options);
  if (solved.summary.status != Status::kConverged) {
    state.SkipWithError(solved.summary.message.c_str());
    return;
  }
  std::vector<Eigen::VectorXd> meshes;
  for (const MpbvpPhaseMesh& p : solved.solution.phases) meshes.push_back(p.tau);
  collocation::CollocationSystem system(bvp, meshes);
  const Eigen::VectorXd z = system.pack(solved.solution);
  SparseLu lu(SparseLuBackend::kKlu);
  Eigen::VectorXd F;
  Eigen::SparseMatrix<double> J;
  std::string error;
  for (auto _ : state) {
    system.jacobian(z, F, J, &error);
    J.makeCompressed();
    lu.factorize(J);
    const Eigen::VectorXd dz = lu.solve(-F);
    benchmark::DoNotOptimize(dz.data());
  }
  state.counters["unknowns"] = system.size();
}
BENCHMARK(VlsCollocationNewtonStep)->Unit(benchmark::kMillisecond);

void OrbitMpbvpRhsWithJacobians(benchmark::State& state) {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  const Eigen::VectorXd y = (Eigen::VectorXd(8) << 1.2, 0.5, 0.1, 0.9, -1.0, 0.0, -0.6, -1.3).finished();
  const Eigen::VectorXd P = Eigen::VectorXd::Zero(bvp.num_parameters());
  Eigen::VectorXd F;
  Eigen::MatrixXd J, Jp;
  std::string error;
  for (auto _ : state) {
    bvp.rhs(0, 0.5, y, P, F, &J, &Jp, &error);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(OrbitMpbvpRhsWithJacobians);

}  // namespace

BENCHMARK_MAIN();
