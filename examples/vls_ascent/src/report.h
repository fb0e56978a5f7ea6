#pragma once
// What vls_ascent writes: summary.json, trajectory.csv, plots, and the
// concise final report on stdout.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ascent_solver.h"
#include "driver/output.h"
#include "driver/plot.h"

namespace vls_ascent {

nlohmann::json summary_json(const std::string& config_name, const std::string& method,
                            const AscentResult& r);
driver::CsvTable trajectory_csv(const AscentResult& r);
std::vector<driver::PlotFigure> figures(const std::string& title);
std::string final_report(const AscentResult& r);

}  // namespace vls_ascent
