#pragma once
// What `vls_ascent --model 3d` writes: summary.json (the 3-D keys),
// trajectory.csv (Cartesian ECI states), plots and the final report. The
// sweep driver reuses the scalar figures (final mass, staging, ...).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ascent3d_solver.h"
#include "driver/output.h"
#include "driver/plot.h"

namespace vls_ascent {

double final_mass_3d(const Ascent3dResult& r);
double final_time_3d(const Ascent3dResult& r);
// Burnout times of every stage but the last, and the coast length (0 without).
std::vector<double> staging_times_3d(const Ascent3dResult& r, double* coast_s = nullptr);

nlohmann::json summary_json_3d(const std::string& config_name, const std::string& method,
                               const Ascent3dResult& r);
driver::CsvTable trajectory_csv_3d(const Ascent3dResult& r);
std::vector<driver::PlotFigure> figures_3d(const std::string& title);
std::string final_report_3d(const Ascent3dResult& r);

}  // namespace vls_ascent
