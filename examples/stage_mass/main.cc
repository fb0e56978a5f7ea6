// stage_mass: mission trade-off derivatives (Table 1, Tewari 8.4) and optimal
// staging (Tewari 8.5, 8.6) by three cross-checked methods. With no
// arguments it runs the lecture's cases; see settings.h for the config file.
#include <chrono>

#include "driver/cli.h"
#include "settings.h"
#include "summary.h"

int main(int argc, char** argv) {
  CLI::App app("Stage-mass optimisation: trade-off derivatives and optimal staging", "stage_mass");
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  std::vector<std::string> methods;
  app.add_option("--methods", methods,
                 "methods to run and cross-check, comma-separated (default sweep,nlopt,lagrange; "
                 "the sweep handles at most 5 stages)")
      ->delimiter(',')
      ->check(CLI::IsMember(stage_mass_driver::all_methods()));
  return driver::run_driver(app, argc, argv, [&]() {
    for (std::size_t i = 0; i < methods.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (methods[i] == methods[j]) throw driver::ConfigError("--methods names '" + methods[i] + "' twice");
      }
    }
    driver::Config config = driver::load_config(common);
    const stage_mass_driver::Settings settings = stage_mass_driver::read_settings(config, methods);
    // Before solving: an unusable or busy --output is a usage error found now.
    driver::OutputDirectory output(common.output);

    const auto start = std::chrono::steady_clock::now();
    stage_mass_driver::RunResults results;
    results.tradeoff = stage_mass_driver::run_tradeoff(settings.tradeoff);
    for (const auto& design : settings.designs) {
      results.designs.push_back(stage_mass_driver::run_design(design, settings.options));
    }
    results.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    for (const std::string& line : stage_mass_driver::report_lines(results)) driver::say(common, line);
    driver::OutputFiles files(output);
    nlohmann::json summary = stage_mass_driver::summary_json(results);
    const auto figures = stage_mass_driver::add_sweep_tables(results, files);
    if (common.no_plots) {
      summary["plots"] = "disabled (--no-plots)";
    } else if (figures.empty()) {
      summary["plots"] = "none (no sweep to plot)";
    } else {
      // Best effort, drawn from the staged tables; the summary says why if not drawn.
      const std::string why = files.draw(figures);
      summary["plots"] = why.empty() ? "see lambda_T_sweep.png" : "not drawn: " + why;
      if (!why.empty()) driver::say(common, "plots not drawn: " + why);
    }
    files.add_json("summary.json", summary);
    files.commit();
    driver::say(common, "results in " + common.output + "/summary.json");
    return stage_mass_driver::exit_code(results);
  });
}
