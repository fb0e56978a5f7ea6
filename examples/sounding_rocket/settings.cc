#include "settings.h"

namespace sounding_rocket_driver {

Settings read_settings(driver::Config& config) {
  Settings s;
  libopt::sounding_rocket::Data& d = s.problem;
  config.read_positive("problem.radius", d.radius);
  config.read_positive("problem.g0", d.g0);
  config.read_positive("problem.m0", d.m0);
  // Burnout below the initial mass; thrust above the weight (or no lift-off).
  config.read("problem.mf_ratio", d.mf_ratio, 0.05, 0.99);
  config.read("problem.thrust_ratio", d.thrust_ratio, 1.05, 100.0);
  config.read_positive("problem.exhaust_ratio", d.exhaust_ratio);
  config.read("problem.drag_ratio", d.drag_ratio, 0.0, 1e6);
  config.read_positive("problem.scale_height_ratio", d.scale_height_ratio);
  config.read("solver.nodes", s.nodes, 5, 2000);
  config.read("solver.guess_points", s.guess_points, 3, 2000);
  config.reject_unknown_keys();
  return s;
}

}  // namespace sounding_rocket_driver
