// lqr_design — LQR gain design, end to end (docs/lqr-gain-design.md).
//
//   lqr_design [--case rendezvous|vlm] [--config FILE] [--output DIR] [--no-plots] [--quiet]
//
// Without --case both cases run. Writes DIR/summary.json, CSV time histories
// and PNG plots. Exit codes: 0 solved and verified, 1 a solve or simulation
// failed (summary written), 2 usage/config error (nothing written), 3 the
// design has no solution (e.g. no control authority at the design time).

#include <chrono>
#include <iostream>
#include <sstream>

#include "case_config.h"
#include "case_output.h"
#include "driver/cli.h"

namespace {

int exit_code_for(libopt::Status status) {
  if (status == libopt::Status::kConverged) return driver::kExitSolved;
  if (status == libopt::Status::kUnreachable) return driver::kExitNoSolution;
  return driver::kExitFailed;
}

std::string format_vlm(const lqr_design::VlmResults& r) {
  std::ostringstream s;
  s.precision(4);
  s << "vlm: KP " << r.design_gains.KP << ", KI " << r.design_gains.KI << ", KD "
    << r.design_gains.KD << "; wn " << r.shape.wn << ", zeta " << r.shape.zeta << ", alpha "
    << r.shape.alpha << "; overshoot " << r.overshoot_pct << " %; peak deflection "
    << r.max_deflection_deg << " deg (commanded " << r.max_commanded_deflection_deg
    << "), tracking error " << r.max_tracking_error_deg << " deg, tail-off deflection "
    << r.tailoff_max_deflection_deg << " deg";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LQR gain design: ATV-ISS rendezvous (Tables 4-7) and VLM pitch control", "lqr_design"};
  driver::CommonOptions common;
  driver::add_common_options(app, common);
  std::string case_name;
  app.add_option("--case", case_name, "rendezvous or vlm (default: both)")
      ->check(CLI::IsMember({"rendezvous", "vlm"}));

  return driver::run_driver(app, argc, argv, [&]() -> int {
    driver::Config config = driver::load_config(common);
    const lqr_design::DesignSettings settings = lqr_design::read_settings(config);
    const bool run_rendezvous = case_name.empty() || case_name == "rendezvous";
    const bool run_vlm = case_name.empty() || case_name == "vlm";
    // Every check before any work, so a bad value never leaves a partial output.
    if (run_rendezvous) lqr_design::validate(settings.rendezvous);
    if (run_vlm) lqr_design::validate(settings.vlm);
    // Before solving: an unusable or busy --output is a usage error found now.
    driver::OutputDirectory output(common.output);

    const auto start = std::chrono::steady_clock::now();
    nlohmann::json summary;
    nlohmann::json cases = nlohmann::json::array();
    libopt::Status status = libopt::Status::kConverged;
    driver::OutputFiles files(output);
    std::vector<driver::PlotFigure> figures;
    // Overall status: a failure (exit 1) outranks "no solution" (exit 3).
    auto merge = [&status](libopt::Status s) {
      if (s == libopt::Status::kConverged) return;
      if (status == libopt::Status::kConverged || status == libopt::Status::kUnreachable) status = s;
    };

    if (run_rendezvous) {
      driver::say(common, "rendezvous: solving " +
                              std::to_string(3 * (1 + 2 * settings.rendezvous.n_max)) +
                              " LQR designs and integrating their responses");
      const auto r = lqr_design::run_rendezvous(settings.rendezvous);
      summary["rendezvous"] = lqr_design::rendezvous_summary(r);
      lqr_design::add_rendezvous_outputs(r, files, figures);
      cases.push_back("rendezvous");
      merge(r.status);
      driver::say(common, "rendezvous: " + libopt::to_string(r.status) +
                              (r.message.empty() ? "" : " (" + r.message + ")"));
    }
    if (run_vlm) {
      const auto r = lqr_design::run_vlm(settings.vlm);
      summary["vlm"] = lqr_design::vlm_summary(settings.vlm, r);
      lqr_design::add_vlm_outputs(r, files, figures);
      cases.push_back("vlm");
      merge(r.status);
      // Peaks only from a completed flight simulation.
      driver::say(common, r.status == libopt::Status::kConverged
                              ? format_vlm(r)
                              : "vlm: " + libopt::to_string(r.status) + " (" + r.message + ")");
    }
    summary["status"] = libopt::to_string(status);
    summary["cases"] = cases;
    summary["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    files.add_json("summary.json", summary);
    if (!common.no_plots) {
      const std::string why = files.draw(figures);
      if (!why.empty()) driver::say(common, "plots: " + why);
    }
    files.commit();
    driver::say(common, "wrote " + common.output + "/summary.json");
    return exit_code_for(status);
  });
}
