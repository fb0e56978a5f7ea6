#include "libopt/problems/orbit_raising.h"

#include <stdexcept>
#include <string>

namespace libopt::orbit_raising {

void validate(const Parameters& p) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("orbit_raising: " + what);
  };
  require(std::isfinite(p.mu) && p.mu > 0, "mu must be positive");
  require(std::isfinite(p.thrust) && p.thrust >= 0, "thrust must be non-negative");
  require(std::isfinite(p.mass_flow) && p.mass_flow >= 0, "mass_flow must be non-negative");
  require(std::isfinite(p.initial_mass) && p.initial_mass > 0, "initial_mass must be positive");
  require(std::isfinite(p.final_time) && p.final_time > 0, "final_time must be positive");
  require(p.initial_mass - p.mass_flow * p.final_time > 0,
          "the mass runs out before final_time (initial_mass - mass_flow * final_time <= 0)");
  require(std::isfinite(p.initial_radius) && p.initial_radius > 0,
          "initial_radius must be positive");
}

OcpProblem make_problem(const Parameters& p) {
  validate(p);
  OcpProblem ocp;
  PhaseOptions phase;
  phase.name = "transfer";
  phase.state_names = {"r", "theta", "u", "v"};
  phase.control_names = {"phi"};
  phase.angle_controls = {true};
  ocp.add_phase(make_phase(TransferPhase{p}), phase);
  ocp.set_event(0, make_event(InitialState{p}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(CircularFinalOrbit{p}), EventTime::fixed(p.final_time),
                {"final orbit", {}});
  return ocp;
}

StateGuess spiral_state_guess(const Parameters& p, int nodes) {
  if (nodes < 2) throw std::invalid_argument("orbit_raising: a guess needs at least two nodes");
  StateGuess g;
  const double r0 = p.initial_radius, n0 = std::sqrt(p.mu / (r0 * r0 * r0));
  g.tau = Eigen::VectorXd::LinSpaced(nodes, 0.0, 1.0);
  g.x.resize(4, nodes);
  for (int j = 0; j < nodes; ++j) {
    const double f = g.tau(j);
    g.x.col(j) << r0 * (1.0 + 0.5 * f), p.final_time * f * n0 * 2.5 / 3.32, 0.0,
        std::sqrt(p.mu / r0) * (1.0 - 0.18 * f);
  }
  return g;
}

}  // namespace libopt::orbit_raising
