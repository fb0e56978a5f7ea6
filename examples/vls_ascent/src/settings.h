#pragma once
// vls_ascent's settings: a named configuration, overridden by the TOML
// config file key by key (unknown keys, wrong types and out-of-range values
// are errors naming the key), and the command line.
#include <cmath>
#include <string>

#include "ascent3d_solver.h"
#include "ascent_solver.h"
#include "driver/config.h"

namespace vls_ascent {

struct Settings {
  std::string config_name = "thesis";
  libopt::vls::Configuration config;
  SolveOptions solve;
  // "planar" (the thesis' model, the default) or "3d" (ascent3d.h).
  std::string model = "planar";
  // The 3-D target (model "3d"): by default the configuration's target
  // radius and i = |latitude| (due east).
  Mission3d mission3d;
};

// Command-line values of the 3-D model; NaN / empty: not given.
struct Cli3d {
  std::string model;
  double inclination_deg = NAN;
  double altitude_km = NAN;
};

// `cli_config_name` / `cli_method` / `cli_threads` / `cli3d` override the
// file when set. The 3-D keys (`model`, `mission.inclination_deg`,
// `mission.target_altitude_km`, `mission.pad_velocity`,
// `mission.azimuth_branch`) need model "3d"; an inclination the pad cannot
// reach is a ConfigError.
Settings read_settings(driver::Config& file, const std::string& cli_config_name,
                       const std::string& cli_method, int cli_threads, const Cli3d& cli3d = {});

}  // namespace vls_ascent
