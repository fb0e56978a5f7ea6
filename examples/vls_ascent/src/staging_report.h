#pragma once
// What vls_ascent --optimize-staging adds: the "staging" object of
// summary.json, staging_path.csv (margin along the split from nominal to
// optimal) with its plot, and lines of the final report.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/output.h"
#include "driver/plot.h"
#include "staging.h"

namespace vls_ascent {

nlohmann::json staging_json(const StagingResult& r);
driver::CsvTable staging_path_csv(const StagingResult& r);
std::vector<driver::PlotFigure> staging_figures(const std::string& title);
std::string staging_report(const StagingResult& r);

}  // namespace vls_ascent
