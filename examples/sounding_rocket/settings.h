#pragma once
// sounding_rocket's settings: the Goddard data (libopt/problems/
// sounding_rocket.h) and solver options, overridden key by key by the TOML
// config:
//
//   [problem]  radius, g0, m0, mf_ratio, thrust_ratio, exhaust_ratio,
//              drag_ratio, scale_height_ratio
//   [solver]   nodes (direct mesh nodes of the first solve), guess_points
#include "driver/config.h"
#include "libopt/problems/sounding_rocket.h"

namespace sounding_rocket_driver {

struct Settings {
  libopt::sounding_rocket::Data problem;
  int nodes = 21;
  int guess_points = 21;
};

// Throws driver::ConfigError naming the key.
Settings read_settings(driver::Config& config);

}  // namespace sounding_rocket_driver
