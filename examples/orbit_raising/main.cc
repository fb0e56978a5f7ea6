// orbit_raising: the Bryson & Ho maximum-radius orbit transfer, solved
// through the public API — state the problem once, generate the indirect
// MPBVP, solve it with a chosen back-end, report.
//
//   orbit_raising [--method collocation|shooting|direct] [--threads N] [--config FILE] [--output DIR]
#include <chrono>
#include <cmath>

#include "driver/cli.h"
#include "driver/output.h"
#include "driver/plot.h"
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/shooting.h"
#include "settings.h"

using namespace libopt;
using orbit_raising_driver::Settings;
using orbit_raising_driver::read_settings;

namespace {

// A guess with no costate information beyond a constant: the problem's
// linear spiral outwards.
MpbvpSolution initial_guess(const IndirectMpbvp& bvp, const Settings& s) {
  PhaseGuess g;
  static_cast<StateGuess&>(g) = orbit_raising::spiral_state_guess(s.problem, s.guess_nodes);
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  return bvp.make_guess({g});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Bryson & Ho maximum-radius orbit transfer"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  std::string method = "collocation";
  int threads = 1;
  app.add_option("--method", method, "solver back-end")
      ->check(CLI::IsMember({"collocation", "shooting", "direct"}));
  app.add_option("--threads", threads, "threads for multiple shooting (0: all cores)")
      ->check(CLI::Range(0, 256));
  return driver::run_driver(app, argc, argv, [&]() -> int {
    driver::Config config = driver::load_config(common);
    const Settings settings = read_settings(config);
    // Before solving: an unusable or busy --output is a usage error found now.
    driver::OutputDirectory output(common.output);

    const auto start = std::chrono::steady_clock::now();
    IndirectMpbvp bvp(orbit_raising::make_problem(settings.problem));
    // The same MPBVP, either back-end.
    Status status;
    std::string message, report;
    int iterations;
    double boundary_residual;
    MpbvpSolution solution;
    OcpTrajectory trajectory;
    if (method == "direct") {
      // The same statement transcribed for Ipopt; its costate estimates are
      // reported where the indirect methods report the exact costates.
      const std::vector<StateGuess> guess = {
          orbit_raising::spiral_state_guess(settings.problem, settings.guess_nodes)};
      const DirectResult r = solve_direct(bvp.problem(), &guess, DirectOptions());
      status = r.status;
      message = r.summary.message;
      report = r.summary.brief_report();
      iterations = r.summary.iterations;
      boundary_residual = r.summary.constraint_violation;
      trajectory = to_trajectory(r);
    } else if (method == "shooting") {
      ShootingOptions options;
      options.segments_per_phase = settings.segments;
      options.threads = threads;
      const ShootingResult r = solve_shooting(bvp, initial_guess(bvp, settings), options);
      status = r.summary.status;
      message = r.summary.message;
      report = r.summary.brief_report();
      iterations = r.summary.iterations;
      boundary_residual = std::max(r.summary.boundary_residual, r.summary.matching_residual);
      solution = r.solution;
    } else {
      CollocationOptions options;
      options.residual_tolerance = settings.residual_tolerance;
      const CollocationResult r = solve_collocation(bvp, initial_guess(bvp, settings), options);
      status = r.summary.status;
      message = r.summary.message;
      report = r.summary.brief_report();
      iterations = r.summary.newton_iterations;
      boundary_residual = r.summary.boundary_residual;
      solution = r.solution;
    }
    if (method != "direct") trajectory = bvp.trajectory(solution);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const bool solved = status == Status::kConverged && trajectory.ok;
    const auto& phase = trajectory.phases[0];
    const double r_final = phase.x(0, phase.x.cols() - 1);
    driver::say(common, report);
    driver::say(common, "r(t_f) = " + std::to_string(r_final));

    nlohmann::json summary = {
        {"status", solved ? "converged"
                          : to_string(status == Status::kConverged ? Status::kUnverified : status)},
        {"message", trajectory.ok ? message : trajectory.error},
        {"method", method},
        {"r_final", r_final},
        {"iterations", iterations},
        {"mesh_points", phase.t.size()},
        {"boundary_residual_max", boundary_residual},
        {"wall_time_s", wall},
    };
    driver::CsvTable csv({"t", "r", "theta", "u", "v", "phi_deg", "lambda_r", "lambda_theta",
                          "lambda_u", "lambda_v", "H"});
    double phi = 0.0;  // thrust angle unwrapped along the trajectory
    for (Eigen::Index j = 0; j < phase.t.size(); ++j) {
      const double raw = phase.u(0, j);
      phi = j == 0 ? raw : phi + std::remainder(raw - phi, 2.0 * M_PI);
      csv.add_row({phase.t(j), phase.x(0, j), phase.x(1, j), phase.x(2, j), phase.x(3, j),
                   phi * 180.0 / M_PI, phase.lambda(0, j), phase.lambda(1, j),
                   phase.lambda(2, j), phase.lambda(3, j), phase.H(j)});
    }
    driver::OutputFiles files(output);
    files.add_json("summary.json", summary);
    files.add_csv("trajectory.csv", csv);
    if (!common.no_plots) {
      const std::string why = files.draw(
          {{"trajectory.png", "Bryson & Ho orbit transfer (" + method + ")", 2,
            {{"trajectory.csv", "t", {"r"}, "radius", "t", "r"},
             {"trajectory.csv", "t", {"u", "v"}, "velocities", "t", ""},
             {"trajectory.csv", "t", {"phi_deg"}, "thrust angle", "t", "deg"},
             {"trajectory.csv", "t", {"lambda_r", "lambda_u", "lambda_v"}, "costates", "t", ""}}}});
      if (!why.empty()) driver::say(common, "plots: " + why);
    }
    files.commit();
    return solved ? driver::kExitSolved : driver::kExitFailed;
  });
}
