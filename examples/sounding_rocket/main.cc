// sounding_rocket: maximum apogee of a sounding rocket with drag (Goddard's
// problem, dimensional), solved through the public API with libopt::solve's
// default strategy: the direct solution shows full thrust – singular –
// coast, and the multi-arc formulation solves that structure exactly
// (docs/bang-bang.md). Writes summary.json, trajectory.csv (states, thrust,
// costates, switching function S = ∂H/∂T) and plots of thrust, switching
// function and altitude.
//
//   sounding_rocket [--config FILE] [--output DIR] [--no-plots] [--quiet]
#include <cmath>

#include "driver/cli.h"
#include "driver/output.h"
#include "driver/plot.h"
#include "libopt/problems/sounding_rocket.h"
#include "libopt/freed_memory.h"
#include "libopt/solve.h"
#include "settings.h"

using namespace libopt;
using sounding_rocket_driver::Settings;
using sounding_rocket_driver::read_settings;

namespace {

// S = ∂H/∂T = λᵀ ∂f/∂T (no running cost), physical units (1/N in J's m).
double switching_function(const OcpProblem& problem, const PhaseTrajectory& p, Eigen::Index j) {
  if (p.lambda.cols() != p.t.size()) return NAN;
  PhaseEvaluation e;
  problem.phase(0).evaluate(p.t(j), p.x.col(j), p.u.col(j), problem.parameters(), DerivativeOrder::kFirst,
                            PhaseVariables::kControls, nullptr, &e);
  return e.dL(0) + p.lambda.col(j).dot(e.df.col(0));
}

nlohmann::json check_value(const SolveResult& r, const std::string& name) {
  const VerificationCheck* c = r.verification.find(name);
  return c ? nlohmann::json(c->value) : nlohmann::json();
}

}  // namespace

int main(int argc, char** argv) {
  libopt::keep_freed_memory();  // each mesh and solve reuses freed pages (libopt/freed_memory.h)
  CLI::App app{"Maximum apogee of a sounding rocket (bang-singular-bang)"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  return driver::run_driver(app, argc, argv, [&]() -> int {
    driver::Config config = driver::load_config(common);
    const Settings settings = read_settings(config);
    driver::OutputDirectory output(common.output);

    const OcpProblem problem = sounding_rocket::make_problem(settings.problem);
    SolveOptions options;  // kAuto, no guess
    options.direct.nodes = settings.nodes;
    options.guess_points = settings.guess_points;
    const SolveResult result = solve(problem, options);
    const OcpTrajectory& trajectory = result.trajectory;
    const bool has_trajectory = !trajectory.phases.empty();
    const bool solved = result.status == Status::kConverged;
    driver::say(common, result.brief_report());
    driver::say(common, result.message);
    const PhaseTrajectory empty;
    const PhaseTrajectory& phase = has_trajectory ? trajectory.phases[0] : empty;
    const Eigen::Index last = phase.t.size() - 1;
    if (has_trajectory) driver::say(common, "apogee h(t_f) = " + std::to_string(phase.x(0, last)) + " m");

    nlohmann::json arcs = nlohmann::json::array(), switches = nlohmann::json::array();
    for (size_t i = 0; i < result.arcs.size(); ++i) {
      const Arc& a = result.arcs[i];
      arcs.push_back({{"kind", to_string(a.kind)}, {"t_begin_s", a.t_begin}, {"t_end_s", a.t_end}});
      if (i > 0) switches.push_back(a.t_begin);
    }
    nlohmann::json steps = nlohmann::json::array();
    for (const SolveStep& s : result.steps)
      steps.push_back({{"method", s.method}, {"status", to_string(s.status)}, {"wall_time_s", s.wall_time_s}});
    nlohmann::json summary = {
        {"status", to_string(result.status)},
        {"message", result.message},
        {"method", result.method},
        {"apogee_m", has_trajectory ? nlohmann::json(phase.x(0, last)) : nlohmann::json()},
        {"burnout_time_s", has_trajectory ? nlohmann::json(trajectory.event_times(1)) : nlohmann::json()},
        {"burnout_speed_m_s", has_trajectory ? nlohmann::json(phase.x(1, last)) : nlohmann::json()},
        {"arcs", arcs},
        {"switching_times_s", switches},
        {"kelley_min", check_value(result, "kelley")},
        {"singular_switching_max", check_value(result, "singular_switching")},
        {"resimulation", check_value(result, "resimulation")},
        {"iterations", result.iterations()},
        {"steps", steps},
        {"verified", result.verified},
        {"wall_time_s", result.wall_time_s},
    };
    driver::CsvTable csv({"t", "h", "v", "m", "thrust", "switching", "lambda_h", "lambda_v", "lambda_m"});
    for (Eigen::Index j = 0; j < phase.t.size(); ++j) {
      const bool costates = phase.lambda.cols() == phase.t.size();
      csv.add_row({phase.t(j), phase.x(0, j), phase.x(1, j), phase.x(2, j), phase.u(0, j),
                   switching_function(problem, phase, j), costates ? phase.lambda(0, j) : NAN,
                   costates ? phase.lambda(1, j) : NAN, costates ? phase.lambda(2, j) : NAN});
    }
    driver::OutputFiles files(output);
    files.add_json("summary.json", summary);
    if (has_trajectory) files.add_csv("trajectory.csv", csv);
    if (has_trajectory && !common.no_plots) {
      const std::string why = files.draw(
          {{"trajectory.png", "Sounding rocket, maximum apogee (" + result.method + ")", 2,
            {{"trajectory.csv", "t", {"thrust"}, "thrust", "t (s)", "N"},
             {"trajectory.csv", "t", {"switching"}, "switching function dH/dT", "t (s)", "m/N"},
             {"trajectory.csv", "t", {"h"}, "altitude", "t (s)", "m"},
             {"trajectory.csv", "t", {"v"}, "speed", "t (s)", "m/s"}}}});
      if (!why.empty()) driver::say(common, "plots: " + why);
    }
    files.commit();
    return solved ? driver::kExitSolved : driver::kExitFailed;
  });
}
