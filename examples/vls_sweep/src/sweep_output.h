#pragma once
// What vls_sweep writes: sweep.csv (one row per point, in point order),
// summary.json (settings, counts, timings) and margin_map.png (contour of
// the margin over altitude × inclination, unreachable points shaded, drawn
// by plot_sweep.py).
#include <string>

#include <nlohmann/json.hpp>

#include "ledger.h"
#include "schedule.h"

namespace vls_sweep {

// Columns, in order; `rank` and `wall_time_s` are the only ones that may
// differ between runs of the same settings.
std::string sweep_csv(const Ledger& ledger);

nlohmann::json sweep_summary(const SweepSettings& settings, const Ledger& ledger, const RunStats& stats,
                             const std::string& checkpoint);

// Draws margin_map.png from sweep.csv in `directory`; "" on success, else why not.
std::string render_margin_map(const std::string& directory, const std::string& title);

}  // namespace vls_sweep
