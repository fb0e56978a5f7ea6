#pragma once
// The options every driver shares and the wrapper that maps errors to the
// conventional exit codes (docs/toolkit.md, "Command-line drivers").

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "driver/config.h"
#include "driver/exit_codes.h"

namespace driver {

struct CommonOptions {
  std::string config_path;     // --config FILE (TOML); empty: built-in defaults
  std::string output = "out";  // --output DIR
  bool no_plots = false;       // --no-plots
  bool quiet = false;          // --quiet
};

// Registers --config, --output, --no-plots and --quiet on `app`.
void add_common_options(CLI::App& app, CommonOptions& options);

// Loads the config named by `options` (an empty Config when none was given).
Config load_config(const CommonOptions& options);

// Parses argv with `app`, then runs `body`. Usage errors, ConfigError and
// std::invalid_argument from the body give exit code 2 with the message on
// stderr; any other exception gives 1. `body` returns the exit code.
int run_driver(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// A progress/log line from a driver (suppressed by --quiet).
void say(const CommonOptions& options, const std::string& line);

}  // namespace driver
