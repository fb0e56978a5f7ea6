// VLS ascent (thesis configuration) by direct transcription: final mass
// against the indirect optimum after the handoff, and the dynamic-pressure
// cap as an active path constraint.

#include <algorithm>
#include <cmath>
#include <iomanip>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/problems/vls/vehicle.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

double final_mass(const DirectResult& r) {
  const Eigen::MatrixXd& x = r.phases.back().x;
  return x(4, x.cols() - 1);
}

// Peak q/q_cap over all points of `r`, evaluated with the path constraints
// of `capped` (g = q/q_cap − 1).
double peak_ratio(const OcpProblem& capped, const DirectResult& r) {
  double peak = 0.0;
  for (int k = 0; k < capped.num_phases(); ++k) {
    if (capped.phase(k).num_path_constraints() == 0) continue;
    const DirectPhaseTrajectory& p = r.phases[k];
    PhaseEvaluation ev;
    for (Eigen::Index i = 0; i < p.t.size(); ++i) {
      capped.phase(k).evaluate(p.t(i), p.x.col(i), p.u.col(i), capped.parameters(),
                               DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &ev);
      peak = std::max(peak, ev.g(0) + 1.0);
    }
  }
  return peak;
}

}  // namespace

TEST_CASE("VLS thesis ascent by direct transcription, handoff, and the dynamic-pressure cap") {
  const vls::Configuration c = vls::named_configuration("thesis");
  const OcpProblem ocp = vls::make_problem(c, {});
  const std::vector<StateGuess> guess = vls::initial_state_guess(c, ocp, 21);
  DirectOptions options;
  // From this 21-node cold guess Ipopt with the exact Hessian wanders for
  // ~1400 iterations into a failed restoration before the automatic
  // quasi-Newton retry converges; start quasi-Newton here to keep the test
  // fast (the exact Hessian is checked against finite differences in
  // transcription_test and converges from vls_ascent's guess).
  options.exact_hessian = false;
  const DirectResult direct = solve_direct(ocp, &guess, options);
  INFO(direct.summary.full_report());
  REQUIRE(direct.status == Status::kConverged);
  const double tf = direct.event_times(direct.event_times.size() - 1);
  CHECK(tf == Approx(326.267).epsilon(1e-5));
  CHECK(final_mass(direct) == Approx(2907.657).epsilon(1e-5));

  const IndirectMpbvp bvp(ocp);
  CollocationOptions co;
  co.residual_tolerance = 1e-8;
  co.newton.max_iterations = 40;
  const CollocationResult indirect = solve_collocation(bvp, to_indirect_guess(bvp, direct), co);
  INFO(indirect.summary.full_report());
  REQUIRE(indirect.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(indirect.solution);
  const Eigen::MatrixXd& lx = tr.phases.back().x;
  const double mf_indirect = lx(4, lx.cols() - 1);
  CHECK(std::abs(final_mass(direct) - mf_indirect) / mf_indirect < 1e-5);
  WARN(std::setprecision(10) << "VLS direct: t_f " << tf << " s, m_f " << final_mass(direct)
                             << " kg (" << direct.summary.brief_report() << "); indirect after handoff: m_f "
                             << mf_indirect << " kg (" << indirect.summary.brief_report() << ")");

  // Dynamic-pressure cap: 45 kPa, below the unconstrained peak.
  vls::AscentOptions capped_options;
  capped_options.max_dynamic_pressure_pa = 45e3;
  const OcpProblem capped = vls::make_problem(c, capped_options);
  const double free_peak = peak_ratio(capped, direct);
  CHECK(free_peak > 1.2);  // about 65 kPa
  // A state-constrained arc: the error estimate of the corners falls slowly,
  // so this solve stays on a fixed mesh.
  DirectOptions cap_options;
  cap_options.nodes = 31;
  cap_options.mesh_refinement = false;
  const DirectResult cap = solve_direct(capped, &guess, cap_options);
  INFO(cap.summary.full_report());
  REQUIRE(cap.status == Status::kConverged);
  const double cap_peak = peak_ratio(capped, cap);
  CHECK(cap_peak <= 1.0 + 1e-6);
  CHECK(cap_peak >= 1.0 - 1e-6);  // active
  const double tf_cap = cap.event_times(cap.event_times.size() - 1);
  CHECK(tf_cap > tf);
  WARN(std::setprecision(10) << "q cap 45 kPa: unconstrained peak " << 45.0 * free_peak
                             << " kPa, capped peak " << 45.0 * cap_peak << " kPa, t_f " << tf_cap
                             << " s, m_f " << final_mass(cap) << " kg ("
                             << cap.summary.brief_report() << ")");
}
