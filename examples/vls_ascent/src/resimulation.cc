#include "resimulation.h"

#include <algorithm>
#include <cmath>

#include "libopt/problems/vls/ascent.h"
#include "libopt/solvers/ode_integrator.h"

namespace vls_ascent {

using namespace libopt;

namespace {

// β(t) through the nodes by Catmull–Rom cubic interpolation (C¹), the
// angle unwrapped along the phase first.
class ControlHistory {
 public:
  explicit ControlHistory(const PhaseTrajectory& p) : t_(p.t) {
    if (p.u.rows() == 0) return;  // unpowered: no thrust direction
    beta_.resize(p.u.cols());
    for (Eigen::Index j = 0; j < p.u.cols(); ++j)
      beta_(j) = j == 0 ? p.u(0, 0) : beta_(j - 1) + std::remainder(p.u(0, j) - beta_(j - 1), 2 * M_PI);
  }
  double operator()(double t) const {
    const Eigen::Index n = beta_.size();
    if (n == 1) return beta_(0);
    const double* b = t_.data();
    Eigen::Index i = std::upper_bound(b, b + n, t) - b - 1;
    i = std::clamp<Eigen::Index>(i, 0, n - 2);
    const double h = t_(i + 1) - t_(i), s = (t - t_(i)) / h;
    auto slope = [&](Eigen::Index j) {
      const Eigen::Index a = std::max<Eigen::Index>(j - 1, 0), c = std::min<Eigen::Index>(j + 1, n - 1);
      return (beta_(c) - beta_(a)) / (t_(c) - t_(a));
    };
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * beta_(i) + (s3 - 2 * s2 + s) * h * slope(i) +
           (-2 * s3 + 3 * s2) * beta_(i + 1) + (s3 - s2) * h * slope(i + 1);
  }

 private:
  Eigen::VectorXd t_, beta_;
};

}  // namespace

ResimulationError resimulate(const vls::Configuration& c, const OcpProblem& problem,
                             const OcpTrajectory& tr) {
  ResimulationError out;
  const vls::PhaseLayout layout = vls::phase_layout(c);
  Eigen::VectorXd x(5);
  x << c.mission.initial_radius_m, 0.0, 0.0, c.mission.initial_tangential_mps, c.mission.liftoff_mass_kg;
  OdeOptions options;
  options.rtol = 1e-12;
  options.atol = 1e-9;
  options.max_steps = 200000;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const PhaseModel& phase = problem.phase(k);
    const ControlHistory beta(tr.phases[k]);
    const bool powered = phase.num_controls() > 0;
    const OdeRhs rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
      PhaseEvaluation e;
      Eigen::VectorXd u(powered ? 1 : 0);
      if (powered) u(0) = beta(t);
      phase.evaluate(t, y, u, problem.parameters(), DerivativeOrder::kValue, PhaseVariables::kAll,
                     nullptr, &e);
      dy = e.f;
      return true;
    };
    const double t0 = tr.event_times(k), t1 = tr.event_times(k + 1);
    const OdeResult r = integrate(rhs, t0, x, {t1}, options);
    if (r.status != Status::kConverged) {
      out.message = "phase " + std::to_string(k) + ": " + r.message;
      return out;
    }
    x = r.states.back();
    const int si = layout.stage_of_phase[k];
    if (k + 1 < problem.num_phases() && si >= 0) x(4) -= c.stages[si].dropped_mass_kg;
  }
  out.ok = true;
  out.final_state = x;
  out.r_m = x(0) - c.mission.target_radius_m;
  out.u_mps = x(2);
  out.v_mps = x(3) - std::sqrt(c.environment.mu / c.mission.target_radius_m);
  return out;
}

double max_dynamic_pressure(const vls::Configuration& c, const OcpTrajectory& tr) {
  vls::AscentPhase phase;
  phase.env = c.environment;
  double q = 0.0;
  for (size_t k = 0; k < tr.phases.size(); ++k) {
    const auto& p = tr.phases[k];
    for (Eigen::Index j = 0; j < p.x.cols(); ++j) {
      const Vec<double> x = p.x.col(j);
      q = std::max(q, phase.dynamic_pressure(x));
    }
  }
  return q;
}

}  // namespace vls_ascent
