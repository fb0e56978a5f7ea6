#pragma once
// orbit_raising's settings: the Bryson & Ho problem and solver options,
// overridden key by key by the TOML config:
//
//   [problem]  mu, thrust, mass_flow, initial_mass, final_time, initial_radius
//   [solver]   residual_tolerance, guess_nodes, segments
#include "driver/config.h"
#include "libopt/problems/orbit_raising.h"

namespace orbit_raising_driver {

struct Settings {
  libopt::orbit_raising::Parameters problem;
  double residual_tolerance = 1e-8;
  int guess_nodes = 21;
  int segments = 16;
};

// Throws driver::ConfigError naming the key, or std::invalid_argument from
// the problem's own checks.
Settings read_settings(driver::Config& config);

}  // namespace orbit_raising_driver
