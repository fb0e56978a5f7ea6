#pragma once
// vls_ascent's settings: a named configuration, overridden by the TOML
// config file key by key (unknown keys, wrong types and out-of-range values
// are errors naming the key), and the command line.
#include <string>

#include "ascent_solver.h"
#include "driver/config.h"

namespace vls_ascent {

struct Settings {
  std::string config_name = "thesis";
  libopt::vls::Configuration config;
  SolveOptions solve;
};

// `cli_config_name` / `cli_method` / `cli_threads` override the file when set.
Settings read_settings(driver::Config& file, const std::string& cli_config_name,
                       const std::string& cli_method, int cli_threads);

}  // namespace vls_ascent
