// orbit_raising: the Bryson & Ho maximum-radius orbit transfer, solved
// through the public API — state the problem once, solve it with
// libopt::solve on a chosen back-end (verified), report.
//
//   orbit_raising [--method collocation|shooting|direct] [--threads N] [--config FILE] [--output DIR]
#include <cmath>

#include "driver/cli.h"
#include "driver/output.h"
#include "driver/plot.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/freed_memory.h"
#include "libopt/solve.h"
#include "settings.h"

using namespace libopt;
using orbit_raising_driver::Settings;
using orbit_raising_driver::read_settings;

namespace {

// A guess with no costate information beyond a constant: the problem's
// linear spiral outwards, λ̃ = (−1, 0, −1, −1) (physical: the cost scale is 1).
Guess initial_guess(const OcpProblem& problem, const Settings& s) {
  const StateGuess spiral = orbit_raising::spiral_state_guess(s.problem, s.guess_nodes);
  GuessPhase g;
  g.tau = spiral.tau;
  g.x = spiral.x;
  const Eigen::VectorXd lambda =
      problem.cost_scale() * Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0).cwiseQuotient(problem.state_scale(0));
  g.lambda = lambda.replicate(1, g.x.cols());
  Guess out;
  out.phases = {g};
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  libopt::keep_freed_memory();  // each mesh and solve reuses freed pages (libopt/freed_memory.h)
  CLI::App app{"Bryson & Ho maximum-radius orbit transfer"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  std::string method = "collocation";
  int threads = 1;
  app.add_option("--method", method, "solver back-end")
      ->check(CLI::IsMember({"collocation", "shooting", "direct"}));
  app.add_option("--threads", threads, "threads for multiple shooting, collocation and the direct evaluations (0: all cores)")
      ->check(CLI::Range(0, 256));
  return driver::run_driver(app, argc, argv, [&]() -> int {
    driver::Config config = driver::load_config(common);
    const Settings settings = read_settings(config);
    // Before solving: an unusable or busy --output is a usage error found now.
    driver::OutputDirectory output(common.output);

    // One statement, one call: the back-end is an option.
    const OcpProblem problem = orbit_raising::make_problem(settings.problem);
    SolveOptions options;
    parse_solve_method(method, &options.method);
    options.collocation.residual_tolerance = settings.residual_tolerance;
    options.shooting.segments_per_phase = settings.segments;
    options.shooting.threads = threads;
    options.collocation.threads = threads;
    options.direct.threads = threads;
    const Guess guess = initial_guess(problem, settings);
    const SolveResult result = solve(problem, options, &guess);
    const OcpTrajectory& trajectory = result.trajectory;
    const bool has_trajectory = !trajectory.phases.empty();
    const bool solved = result.status == Status::kConverged;
    driver::say(common, result.brief_report());
    if (!solved) driver::say(common, result.message);
    const PhaseTrajectory empty;
    const PhaseTrajectory& phase = has_trajectory ? trajectory.phases[0] : empty;
    // Values of a solution only: a failed solve reports none (null), never
    // the guess's.
    const nlohmann::json r_final = has_trajectory ? nlohmann::json(phase.x(0, phase.x.cols() - 1)) : nlohmann::json();
    const VerificationCheck* events = result.verification.find("event_residual");
    if (has_trajectory) driver::say(common, "r(t_f) = " + std::to_string(phase.x(0, phase.x.cols() - 1)));

    nlohmann::json summary = {
        {"status", to_string(result.status)},
        {"message", result.message},
        {"method", method},
        {"r_final", r_final},
        {"iterations", result.iterations()},
        {"mesh_points", phase.t.size()},
        {"boundary_residual_max", events ? nlohmann::json(events->value) : nlohmann::json()},
        {"verified", result.verified},
        {"wall_time_s", result.wall_time_s},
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
    if (has_trajectory) files.add_csv("trajectory.csv", csv);
    if (has_trajectory && !common.no_plots) {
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
