// vls_sweep: payload-margin map of the 3-D VLS ascent over target altitude ×
// inclination, each point warm-started from a fixed grid neighbour; on one
// process or on MPI ranks (docs/sweep.md).
//
//   vls_sweep [--config-name thesis|nominal-3stage|vls-4stage] [--config FILE]
//             [--altitudes-km A:B:N|x,y,..] [--inclinations-deg A:B:N|x,y,..] [--quick]
//             [--method direct|direct+indirect|collocation|shooting] [--max-points N]
//             [--no-resume] [--output DIR] [--no-plots] [--quiet]
//   mpirun -n N vls_sweep ...
#include <cmath>
#include <cstdlib>
#include <memory>

#include "driver/cli.h"
#include "driver/output.h"
#include "libopt/freed_memory.h"
#include "ledger.h"
#include "schedule.h"
#include "sweep_output.h"

#ifdef LIBOPT_SWEEP_MPI
#include <mpi.h>
#endif

namespace {

using namespace vls_sweep;

struct Cli {
  std::string config_name, method, altitudes, inclinations;
  bool quick = false, no_resume = false;
  int max_points = -1;
  int max_iterations = 0;
};

// The sweep's settings: built-in defaults, the config file, the command line.
SweepSettings read_settings(driver::Config& file, const Cli& cli) {
  SweepSettings s;
  file.read("config_name", s.config_name, libopt::vls::configuration_names());
  if (!cli.config_name.empty()) s.config_name = cli.config_name;
  s.config = libopt::vls::named_configuration(s.config_name);
  s.solve.method = "direct+indirect";
  file.read("solver.method", s.solve.method, {"direct", "direct+indirect", "collocation", "shooting"});
  if (!cli.method.empty()) s.solve.method = cli.method;
  file.read("solver.residual_tolerance", s.solve.residual_tolerance, 1e-12, 1e-3);
  file.read("solver.guess_nodes", s.solve.guess_nodes, 3, 1000);
  // Warm starts converge in tens of Ipopt iterations; an infeasible point
  // (beyond the reachable region) would otherwise run Ipopt's restoration
  // for minutes before the minimum-violation solve takes over.
  s.solve.direct_max_iterations = 300;
  file.read("solver.max_iterations", s.solve.direct_max_iterations, 10, 100000);
  if (cli.max_iterations > 0) s.solve.direct_max_iterations = cli.max_iterations;
  std::string pad = "earth_rotation", branch = "northward";
  file.read("mission.pad_velocity", pad, {"earth_rotation", "mission_tangential"});
  file.read("mission.azimuth_branch", branch, {"northward", "southward"});
  s.pad_velocity = pad == "earth_rotation" ? libopt::vls::PadVelocity::kEarthRotation
                                           : libopt::vls::PadVelocity::kMissionTangential;
  s.branch = branch == "northward" ? libopt::vls::AzimuthBranch::kNorthward : libopt::vls::AzimuthBranch::kSouthward;
  const double lat = std::abs(s.config.environment.latitude_deg);
  const double h0 = (s.config.mission.target_radius_m - s.config.environment.earth_radius_m) / 1000.0;
  // Default: the study grid, 40 altitudes × 25 inclinations (10³ points).
  s.grid.altitudes_km = parse_axis("300:1000:40", "altitudes");
  s.grid.inclinations_deg = parse_axis(std::to_string(lat) + ":50:25", "inclinations");
  if (cli.quick) {
    // 3 × 3 around the configuration's own target, due east and a little north.
    s.grid.altitudes_km = {h0 - 25.0, h0, h0 + 25.0};
    s.grid.inclinations_deg = {lat, lat + 1.5, lat + 3.0};
  }
  file.read("sweep.altitudes_km", s.grid.altitudes_km);
  file.read("sweep.inclinations_deg", s.grid.inclinations_deg);
  try {
    if (!cli.altitudes.empty()) s.grid.altitudes_km = parse_axis(cli.altitudes, "--altitudes-km");
    if (!cli.inclinations.empty()) s.grid.inclinations_deg = parse_axis(cli.inclinations, "--inclinations-deg");
  } catch (const std::invalid_argument& e) {
    throw driver::ConfigError(e.what());
  }
  file.reject_unknown_keys();
  // Every point is checked before anything is solved.
  for (size_t k = 0; k < s.grid.altitudes_km.size(); ++k)
    if (!(s.config.environment.earth_radius_m + 1000.0 * s.grid.altitudes_km[k] > s.config.mission.initial_radius_m) ||
        (k > 0 && !(s.grid.altitudes_km[k] > s.grid.altitudes_km[k - 1])))
      throw driver::ConfigError("altitudes must be increasing and above the pad (" +
                                std::to_string(s.grid.altitudes_km[k]) + " km)");
  for (size_t k = 0; k < s.grid.inclinations_deg.size(); ++k) {
    try {
      libopt::vls::check_inclination(s.config, s.grid.inclinations_deg[k] * M_PI / 180.0);
    } catch (const std::invalid_argument& e) {
      throw driver::ConfigError(std::string("inclinations: ") + e.what());
    }
    if (k > 0 && !(s.grid.inclinations_deg[k] > s.grid.inclinations_deg[k - 1]))
      throw driver::ConfigError("inclinations must be increasing");
  }
  return s;
}

#ifdef LIBOPT_SWEEP_MPI
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  libopt::keep_freed_memory();  // each mesh and solve reuses freed pages (libopt/freed_memory.h)
  int rank = 0, size = 1;
  bool mpi = false;
#ifdef LIBOPT_SWEEP_MPI
  // Only under mpirun: a plain run needs no MPI runtime at all.
  // PMPI_Comm_rank / PMPI_Finalize, not MPI_*: Debian's sequential MUMPS
  // (under Ipopt) exports stub MPI_Init, MPI_Comm_rank, MPI_Finalize and
  // MPI_Wtime that would shadow OpenMPI's (every rank would be rank 0);
  // the profiling names are OpenMPI's alone (see schedule.h).
  if (launched_by_mpirun()) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    mpi = true;
  }
#endif
  CLI::App app{"Payload-margin map of the 3-D VLS ascent over target altitude x inclination"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  Cli cli;
  app.add_option("--config-name", cli.config_name, "vehicle configuration (default: vls-4stage)")
      ->check(CLI::IsMember(libopt::vls::configuration_names()));
  app.add_option("--method", cli.method, "solve of each point (default: direct+indirect)")
      ->check(CLI::IsMember({"direct", "direct+indirect", "collocation", "shooting"}));
  app.add_option("--altitudes-km", cli.altitudes, "target altitudes: start:stop:count or a,b,c (default 300:1000:40)");
  app.add_option("--inclinations-deg", cli.inclinations,
                 "inclinations: start:stop:count or a,b,c (default |latitude|:50:25)");
  app.add_flag("--quick", cli.quick, "3 x 3 grid around the configuration's target (smoke test)");
  app.add_option("--max-points", cli.max_points, "stop after solving this many points (resume later)")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--max-iterations", cli.max_iterations, "Ipopt iterations per mesh of a direct solve (default 300)")
      ->check(CLI::Range(10, 100000));
  app.add_flag("--no-resume", cli.no_resume, "ignore an existing checkpoint and start over");
  if (rank != 0) common.quiet = true;
  const int code = driver::run_driver(app, argc, argv, [&]() -> int {
    if (rank != 0) common.quiet = true;
    driver::Config file = driver::load_config(common);
    const SweepSettings settings = read_settings(file, cli);
    const std::string checkpoint = common.output + "/checkpoint.jsonl";
    std::unique_ptr<Ledger> ledger;
    int ok = 1;
    std::string why;
    if (rank == 0) {
      try {
        ledger = std::make_unique<Ledger>(settings, checkpoint, !cli.no_resume);
      } catch (const driver::ConfigError& e) {
        ok = 0;
        why = e.what();
      }
    }
#ifdef LIBOPT_SWEEP_MPI
    if (mpi) MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
    if (!ok) {
      if (rank == 0) throw driver::ConfigError(why);
      return driver::kExitUsage;
    }
    const auto say = [&](const std::string& line) { driver::say(common, line); };
    say("vls_sweep: configuration '" + settings.config_name + "', " + std::to_string(settings.grid.num_altitudes()) +
        " altitudes x " + std::to_string(settings.grid.num_inclinations()) + " inclinations, method " +
        settings.solve.method + ", " + std::to_string(size) + " rank" + (size == 1 ? "" : "s") +
        (ledger && ledger->num_loaded() ? ", " + std::to_string(ledger->num_loaded()) + " points from the checkpoint"
                                        : ""));
    RunOptions options;
    options.max_points = cli.max_points;
    options.say = say;
    RunStats stats;
#ifdef LIBOPT_SWEEP_MPI
    if (mpi) stats = run_mpi(settings, ledger.get(), options);
    else
#endif
      stats = run_serial(settings, *ledger, options);
    if (rank != 0) return driver::kExitSolved;
    driver::OutputFiles files(common.output);
    files.add("sweep.csv", sweep_csv(*ledger));
    const nlohmann::json summary = sweep_summary(settings, *ledger, stats, checkpoint);
    files.add_json("summary.json", summary);
    files.commit();
    if (!common.no_plots) {
      const std::string why_not = render_margin_map(common.output, "VLS " + settings.config_name + " 3-D: margin (kg)");
      if (!why_not.empty()) say("plots: " + why_not);
    }
    const auto& c = summary.at("counts");
    say("done " + std::to_string(ledger->num_done()) + "/" + std::to_string(settings.grid.size()) + ": " +
        std::to_string(c.at("converged").get<int>()) + " verified, " + std::to_string(c.at("unverified").get<int>()) +
        " unverified, " + std::to_string(c.at("unreachable").get<int>()) + " unreachable, " +
        std::to_string(c.at("failed").get<int>()) + " failed; " + std::to_string(stats.wall_time_s) + " s on " +
        std::to_string(stats.ranks) + " rank(s); results in " + common.output);
    if (!stats.complete) {
      say("incomplete: run the same command again to resume from " + checkpoint);
      return driver::kExitFailed;
    }
    return driver::kExitSolved;
  });
#ifdef LIBOPT_SWEEP_MPI
  if (mpi) PMPI_Finalize();
#endif
  (void)mpi;
  (void)size;
  return code;
}
