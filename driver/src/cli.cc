#include "driver/cli.h"

#include <iostream>
#include <stdexcept>

namespace driver {

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--config", options.config_path, "TOML file overriding built-in defaults");
  app.add_option("--output", options.output, "output directory (default ./out)");
  app.add_flag("--no-plots", options.no_plots, "do not draw PNG plots");
  app.add_flag("--quiet", options.quiet, "print only errors");
}

Config load_config(const CommonOptions& options) {
  if (options.config_path.empty()) return Config();
  return Config::load(options.config_path);
}

int run_driver(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n"
              << "Run with --help for the options.\n";
    return kExitUsage;
  }
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << app.get_name() << ": invalid input: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return kExitFailed;
  }
}

void say(const CommonOptions& options, const std::string& line) {
  if (!options.quiet) std::cout << line << std::endl;
}

}  // namespace driver
