#pragma once
// What lqr_design writes: summary.json sections, CSV time histories (header
// with unit suffixes) and the plot figures drawn from them.

#include <vector>

#include <nlohmann/json.hpp>

#include "driver/output.h"
#include "driver/plot.h"
#include "rendezvous_case.h"
#include "vlm_case.h"

namespace lqr_design {

// {"status", "variants": [{subsystem, approach, weight, n, K, u0,
//  state_amplitude, control_amplitude}, ...]} (message when failed).
nlohmann::json rendezvous_summary(const RendezvousResults& results);
// {"status", design_time_s, KP, KI, KD, wn, zeta, alpha, overshoot_pct,
//  max_deflection_deg, max_commanded_deflection_deg, max_tracking_error_deg,
//  tailoff_max_deflection_deg, no_authority_times_s}.
nlohmann::json vlm_summary(const VlmSettings& settings, const VlmResults& results);

// Stages the CSV files and appends the figures that plot them.
void add_rendezvous_outputs(const RendezvousResults& results, driver::OutputFiles& files,
                            std::vector<driver::PlotFigure>& figures);
void add_vlm_outputs(const VlmResults& results, driver::OutputFiles& files,
                     std::vector<driver::PlotFigure>& figures);

}  // namespace lqr_design
