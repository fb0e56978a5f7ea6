// vls_ascent: optimal ascent of the VLS launcher to a circular orbit.
//
//   vls_ascent [--config-name thesis|nominal-3stage|vls-4stage] [--config FILE]
//              [--method collocation|shooting|direct|direct+indirect] [--threads N] [--output DIR]
//              [--no-plots] [--quiet]
//              [--model planar|3d] [--inclination-deg I] [--altitude-km H]
//              [--optimize-staging]
#include "ascent3d_solver.h"
#include "ascent_solver.h"
#include "driver/cli.h"
#include "libopt/freed_memory.h"
#include "report.h"
#include "report3d.h"
#include "settings.h"
#include "staging_report.h"

namespace {

// --model 3d: the ascent to an inclined orbit (ascent3d_solver.h).
// `output` is the directory main() locked: the files go through it.
int run_3d(const driver::CommonOptions& common, const vls_ascent::Settings& settings, driver::OutputDirectory& output) {
  const vls_ascent::Ascent3dResult result =
      vls_ascent::solve_ascent_3d(settings.config, settings.mission3d, settings.solve);
  driver::OutputFiles files(output);
  files.add_json("summary.json", vls_ascent::summary_json_3d(settings.config_name, settings.solve.method, result));
  const bool has_trajectory = !result.trajectory.phases.empty();
  if (has_trajectory) files.add_csv("trajectory.csv", vls_ascent::trajectory_csv_3d(result));
  files.commit();
  if (has_trajectory && !common.no_plots) {
    const std::string why =
        driver::render_plots(common.output, vls_ascent::figures_3d("VLS " + settings.config_name + " 3-D"));
    if (!why.empty()) driver::say(common, "plots: " + why);
  }
  driver::say(common, vls_ascent::final_report_3d(result));
  driver::say(common, "results in " + common.output);
  if (result.status == libopt::Status::kConverged) return driver::kExitSolved;
  if (result.status == libopt::Status::kUnreachable) return driver::kExitNoSolution;
  return driver::kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  libopt::keep_freed_memory();  // each mesh and solve reuses freed pages (libopt/freed_memory.h)
  CLI::App app{"Minimum-time (or maximum-mass) ascent of the VLS to a circular orbit"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  std::string config_name, method;
  int threads = -1;
  app.add_option("--config-name", config_name, "vehicle configuration")
      ->check(CLI::IsMember(libopt::vls::configuration_names()));
  app.add_option("--method", method, "solver back-end (default: collocation)")
      ->check(CLI::IsMember({"collocation", "shooting", "direct", "direct+indirect"}));
  app.add_option("--threads", threads, "threads for multiple shooting, collocation and the direct solves' evaluations (0: all cores)")
      ->check(CLI::Range(0, 256));
  bool optimize_staging = false;
  app.add_flag("--optimize-staging", optimize_staging,
               "also optimise the propellant of every stage but the last with the trajectory (docs/staging.md)");
  vls_ascent::Cli3d cli3d;
  app.add_option("--model", cli3d.model, "ascent model (default: planar)")->check(CLI::IsMember({"planar", "3d"}));
  app.add_option("--inclination-deg", cli3d.inclination_deg,
                 "3-D: target inclination (default: |launch latitude|, due east)")
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--altitude-km", cli3d.altitude_km, "3-D: target altitude (default: the configuration's)")
      ->check(CLI::Range(1e-3, 1e6));
  return driver::run_driver(app, argc, argv, [&]() -> int {
    driver::Config file = driver::load_config(common);
    vls_ascent::Settings settings = vls_ascent::read_settings(file, config_name, method, threads, cli3d);
    settings.solve.progress = [&](const std::string& line) { driver::say(common, line); };
    if (optimize_staging && settings.model == "3d")
      throw driver::ConfigError("--optimize-staging is for the planar model (not --model 3d)");
    if (optimize_staging && !settings.config.mission.coast_before_last_stage)
      throw driver::ConfigError("--optimize-staging needs the coast before the last stage "
                                "(mission.coast_before_last_stage = true)");
    if (optimize_staging && (settings.config.stages.size() < 2 || settings.config.stages.back().dropped_mass_kg != 0.0))
      throw driver::ConfigError("--optimize-staging needs a vehicle of at least two stages whose last stage drops "
                                "no structure (e.g. --config-name vls-4stage)");
    // Before solving: an unusable or busy --output is a usage error found now.
    driver::OutputDirectory output(common.output);
    driver::say(common, "vls_ascent: configuration '" + settings.config_name + "', method " +
                            settings.solve.method + (settings.model == "3d" ? ", 3-D model" : ""));
    if (settings.model == "3d") return run_3d(common, settings, output);
    const vls_ascent::AscentResult result = vls_ascent::solve_ascent(settings.config, settings.solve);
    vls_ascent::StagingResult staging;
    if (optimize_staging && result.status == libopt::Status::kConverged)
      staging = vls_ascent::optimise_staging(settings.config, settings.solve, result);

    driver::OutputFiles files(output);
    nlohmann::json summary = vls_ascent::summary_json(settings.config_name, settings.solve.method, result);
    if (optimize_staging) summary["staging"] = vls_ascent::staging_json(staging);
    files.add_json("summary.json", summary);
    const bool has_trajectory = !result.trajectory.phases.empty();
    if (has_trajectory) files.add_csv("trajectory.csv", vls_ascent::trajectory_csv(result));
    std::vector<driver::PlotFigure> plots = vls_ascent::figures("VLS " + settings.config_name);
    if (!staging.path.empty()) {
      files.add_csv("staging_path.csv", vls_ascent::staging_path_csv(staging));
      for (auto& f : vls_ascent::staging_figures("VLS " + settings.config_name)) plots.push_back(f);
    }
    if (has_trajectory && !common.no_plots) {
      const std::string why = files.draw(plots);
      if (!why.empty()) driver::say(common, "plots: " + why);
    }
    files.commit();
    driver::say(common, vls_ascent::final_report(result));
    if (optimize_staging) driver::say(common, vls_ascent::staging_report(staging));
    driver::say(common, "results in " + common.output);
    if (optimize_staging && staging.status != libopt::Status::kConverged &&
        result.status == libopt::Status::kConverged)
      return driver::kExitFailed;
    if (result.status == libopt::Status::kConverged) return driver::kExitSolved;
    if (result.status == libopt::Status::kUnreachable || result.status == libopt::Status::kInfeasible)
      return driver::kExitNoSolution;
    return driver::kExitFailed;
  });
}
