#include "settings.h"

namespace orbit_raising_driver {

Settings read_settings(driver::Config& config) {
  Settings s;
  config.read_positive("problem.mu", s.problem.mu);
  config.read("problem.thrust", s.problem.thrust, 0.0, 10.0);
  config.read("problem.mass_flow", s.problem.mass_flow, 0.0, 10.0);
  config.read_positive("problem.initial_mass", s.problem.initial_mass);
  config.read_positive("problem.final_time", s.problem.final_time);
  config.read_positive("problem.initial_radius", s.problem.initial_radius);
  config.read("solver.residual_tolerance", s.residual_tolerance, 1e-12, 1e-2);
  config.read("solver.guess_nodes", s.guess_nodes, 3, 10000);
  config.read("solver.segments", s.segments, 1, 10000);
  config.reject_unknown_keys();
  libopt::orbit_raising::validate(s.problem);
  return s;
}

}  // namespace orbit_raising_driver
