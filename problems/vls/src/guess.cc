#include "libopt/problems/vls/guess.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "libopt/problems/vls/ascent.h"

namespace libopt::vls {

std::vector<StateGuess> initial_state_guess(const Configuration& c, const OcpProblem& problem,
                                            int nodes) {
  const PhaseLayout layout = phase_layout(c);
  const int N = problem.num_phases();
  if (N != layout.num_phases())
    throw std::invalid_argument("initial_state_guess: the problem has " + std::to_string(N) +
                                " phases, the configuration " +
                                std::to_string(layout.num_phases()));
  std::vector<double> te(N + 1);
  for (int e = 0; e <= N; ++e) te[e] = problem.event_time(e).value;
  const double tf = te[N];
  const double r0 = c.mission.initial_radius_m, rf = c.mission.target_radius_m;
  const double v0 = c.mission.initial_tangential_mps;
  const double vf = std::sqrt(c.environment.mu / rf);
  std::vector<StateGuess> out(N);
  double mass = c.mission.liftoff_mass_kg;
  for (int k = 0; k < N; ++k) {
    const int si = layout.stage_of_phase[k];
    const double flow = si >= 0 ? c.stages[si].mass_flow_kgps : 0.0;
    StateGuess& g = out[k];
    g.tau = Eigen::VectorXd::LinSpaced(nodes, 0.0, 1.0);
    g.x.resize(5, nodes);
    for (int j = 0; j < nodes; ++j) {
      const double t = te[k] + g.tau(j) * (te[k + 1] - te[k]);
      const double s = t / tf;
      // Radius along a smoothstep, radial speed its derivative, tangential
      // speed growing quadratically; σ integrates v/r roughly.
      g.x(0, j) = r0 + (rf - r0) * s * s * (3.0 - 2.0 * s);
      g.x(1, j) = (v0 * t + (vf - v0) * t * s / 3.0) / r0;
      g.x(2, j) = (rf - r0) * 6.0 * s * (1.0 - s) / tf;
      g.x(3, j) = v0 + (vf - v0) * s * s;
      g.x(4, j) = mass - flow * (t - te[k]);
    }
    if (si >= 0) mass = mass - flow * (te[k + 1] - te[k]) - c.stages[si].dropped_mass_kg;
  }
  return out;
}

Guess cold_start_guess(const Configuration& c, const OcpProblem& problem, int nodes) {
  const std::vector<StateGuess> states = initial_state_guess(c, problem, nodes);
  const Eigen::VectorXd scaled = (Eigen::VectorXd(5) << -1.0, 0.0, -1.0, -1.0, 0.0).finished();
  Guess g;
  for (int k = 0; k < problem.num_phases(); ++k) {
    GuessPhase p;
    p.tau = states[k].tau;
    p.x = states[k].x;
    // λ = (J/D) λ̃ (libopt/scaling.h).
    const Eigen::VectorXd lambda = problem.cost_scale() * scaled.cwiseQuotient(problem.state_scale(k));
    p.lambda = lambda.replicate(1, p.x.cols());
    g.phases.push_back(std::move(p));
  }
  return g;
}

}  // namespace libopt::vls
