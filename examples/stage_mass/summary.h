#pragma once
// Results of a stage_mass run as summary.json, sweep CSVs, plot figures,
// console lines and the exit code (docs/toolkit.md conventions).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases.h"
#include "driver/output.h"
#include "driver/plot.h"

namespace stage_mass_driver {

struct RunResults {
  TradeoffReport tradeoff;
  std::vector<DesignReport> designs;
  double wall_time_s = 0;
};

// summary.json: status, tradeoff (list of {k, dmL_dms, dmL_dmp, ...}),
// designs (list of {name, lambda, lambda_T, stage_propellant_kg,
// stage_structure_kg, liftoff_mass_kg, active_bounds, ...}), wall_time_s.
// Design stages are numbered from 1 as in the lecture; trade-off stages from 0
// as in Table 1.
nlohmann::json summary_json(const RunResults& results);

// 0 all designs verified; 1 a method failed or disagreed; 3 a Δv out of reach.
int exit_code(const RunResults& results);

// One CSV per sweep level (λ_T over log10 α_2, maximised over further α)
// staged in `files`, and the figure that plots them.
std::vector<driver::PlotFigure> add_sweep_tables(const RunResults& results, driver::OutputFiles& files);

// Human-readable lines for the console.
std::vector<std::string> report_lines(const RunResults& results);

}  // namespace stage_mass_driver
