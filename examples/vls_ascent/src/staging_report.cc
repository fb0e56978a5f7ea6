#include "staging_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vls_ascent {

using namespace libopt;

nlohmann::json staging_json(const StagingResult& r) {
  using nlohmann::json;
  json s = {{"status", to_string(r.status)},
            {"message", r.message},
            {"nominal_margin_kg", r.nominal_margin_kg},
            {"nominal_delta_v_mps", r.nominal_delta_v_mps}};
  if (r.propellant_kg.empty()) return s;
  json paths = json::array();
  for (const StagingPathPoint& p : r.path)
    paths.push_back({{"s", p.s},
                     {"propellant_kg", p.propellant_kg},
                     {"margin_kg", p.margin_kg},
                     {"idealised_margin_kg", p.idealised_margin_kg},
                     {"verified", p.verified}});
  s.update({{"propellant_kg", r.propellant_kg},
            {"structure_kg", r.structure_kg},
            {"margin_kg", r.margin_kg},
            {"margin_gain_kg", r.margin_kg - r.nominal_margin_kg},
            {"final_mass_direct_kg", r.final_mass_direct_kg},
            {"final_mass_indirect_kg", r.final_mass_indirect_kg},
            {"coast_s", r.coast_s},
            {"indirect_statement", r.indirect_statement},
            {"active_bounds", r.active_bounds},
            {"dmargin_dp_nominal", r.dmargin_dp_nominal},
            {"dmargin_dp_optimal", r.dmargin_dp_optimal},
            {"idealised_propellant_kg", r.idealised.propellant_kg},
            {"idealised_margin_kg", r.idealised.margin_kg},
            {"idealised_status", to_string(r.idealised.status)},
            {"idealised_flown_margin_kg", r.idealised_flown_verified ? json(r.idealised_flown_margin_kg) : json(nullptr)},
            {"idealised_flown_verified", r.idealised_flown_verified},
            {"idealised_flown_status", to_string(r.idealised_flown_status)},
            {"idealised_flown_message", r.idealised_flown_message},
            {"idealised_closest", r.idealised_closest_solved
                                      ? json{{"miss_radius_m", r.idealised_miss_r_m},
                                             {"miss_radial_velocity_mps", r.idealised_miss_u_mps},
                                             {"miss_horizontal_velocity_mps", r.idealised_miss_v_mps},
                                             {"final_mass_kg", r.idealised_closest_mass_kg},
                                             {"final_time_s", r.idealised_closest_time_s}}
                                      : json(nullptr)},
            {"idealised_flown_wall_time_s", r.idealised_flown_wall_time_s},
            {"path", paths},
            {"direct_wall_time_s", r.direct_wall_time_s},
            {"indirect_wall_time_s", r.indirect_wall_time_s},
            {"wall_time_s", r.wall_time_s}});
  return s;
}

driver::CsvTable staging_path_csv(const StagingResult& r) {
  std::vector<std::string> columns = {"s"};
  const size_t n = r.path.empty() ? 0 : r.path.front().propellant_kg.size();
  for (size_t j = 0; j < n; ++j) columns.push_back("p" + std::to_string(j + 1) + "_kg");
  columns.insert(columns.end(), {"margin_kg", "idealised_margin_kg", "verified"});
  driver::CsvTable csv(columns);
  for (const StagingPathPoint& p : r.path) {
    std::vector<double> row = {p.s};
    row.insert(row.end(), p.propellant_kg.begin(), p.propellant_kg.end());
    row.insert(row.end(), {p.margin_kg, p.idealised_margin_kg, p.verified ? 1.0 : 0.0});
    csv.add_row(row);
  }
  return csv;
}

std::vector<driver::PlotFigure> staging_figures(const std::string& title) {
  const std::string csv = "staging_path.csv";
  return {{"staging_margin.png", title + ": margin, split from nominal (s = 0) to optimal (s = 1)", 1,
           {{csv, "s", {"margin_kg", "idealised_margin_kg"}, "margin m(t_f) - 427 kg: flown, rocket equation",
             "s", "kg"},
            {csv, "s", {"p1_kg", "p2_kg", "p3_kg"}, "propellant of stages 1-3", "s", "kg"}}}};
}

std::string staging_report(const StagingResult& r) {
  std::ostringstream s;
  char line[512];
  s << "staging: " << to_string(r.status) << " (" << r.message << ")\n";
  if (r.propellant_kg.empty()) return s.str();
  s << "  propellant (kg):";
  for (double p : r.propellant_kg) s << " " << std::round(p * 10) / 10;
  s << "; structure (kg):";
  for (double m : r.structure_kg) s << " " << std::round(m * 10) / 10;
  s << "\n";
  std::snprintf(line, sizeof line,
                "  m(t_f) direct %.4f kg, indirect %.4f kg (%s); margin %.2f kg, nominal %.2f kg (gain %.2f kg); "
                "coast %.3f s\n",
                r.final_mass_direct_kg, r.final_mass_indirect_kg, r.indirect_statement.c_str(), r.margin_kg,
                r.nominal_margin_kg, r.margin_kg - r.nominal_margin_kg, r.coast_s);
  s << line;
  for (const std::string& b : r.active_bounds) s << "  active bound: " << b << "\n";
  auto row = [&](const char* name, const std::vector<double>& v) {
    s << "  dmargin/dp " << name << ":";
    for (double d : v) {
      std::snprintf(line, sizeof line, " %+.5f", d);
      s << line;
    }
    s << "\n";
  };
  row("nominal", r.dmargin_dp_nominal);
  row("optimal", r.dmargin_dp_optimal);
  s << "  idealised (rocket equation at the nominal dv " << std::round(r.nominal_delta_v_mps * 10) / 10 << " m/s):";
  for (double p : r.idealised.propellant_kg) s << " " << std::round(p * 10) / 10;
  std::snprintf(line, sizeof line, " kg, predicted margin %.2f kg, ", r.idealised.margin_kg);
  s << line;
  if (r.idealised_flown_verified) {
    std::snprintf(line, sizeof line, "flown %.2f kg\n", r.idealised_flown_margin_kg);
    s << line;
  } else {
    s << "flown: " << (r.idealised_flown_status == Status::kUnreachable ? "" : "no verified ascent: ")
      << r.idealised_flown_message << "\n";
  }
  std::snprintf(line, sizeof line, "  wall time: direct %.2f s, indirect %.2f s, all staging %.2f s\n",
                r.direct_wall_time_s, r.indirect_wall_time_s, r.wall_time_s);
  s << line;
  return s.str();
}

}  // namespace vls_ascent
