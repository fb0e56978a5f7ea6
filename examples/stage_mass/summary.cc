#include "summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "driver/exit_codes.h"

namespace stage_mass_driver {
namespace {

using libopt::Status;
using nlohmann::json;

std::vector<int> one_based(const std::vector<int>& stages) {
  std::vector<int> out;
  for (int k : stages) out.push_back(k + 1);
  return out;
}

json method_json(const libopt::stage_mass::StagingSolution& s) {
  json j = {{"status", libopt::to_string(s.status)},
            {"lambda", s.lambda},
            {"lambda_T", s.lambda_T},
            {"active_bounds", one_based(s.active_bounds)},
            {"evaluations", s.evaluations}};
  if (!s.message.empty()) j["message"] = s.message;
  return j;
}

json design_json(const DesignReport& d) {
  const auto& p = d.design.problem;
  json j = {{"name", d.design.name},
            {"status", libopt::to_string(d.status)},
            {"delta_v_mps", p.delta_v_mps},
            {"payload_kg", p.payload_kg},
            {"exhaust_velocity_mps", p.exhaust_velocity_mps},
            {"structural_ratio", p.structural_ratio},
            {"max_delta_v_mps", d.max_delta_v_mps}};
  if (!d.message.empty()) j["message"] = d.message;
  if (d.status == Status::kUnreachable || d.status == Status::kInvalidInput) {
    j["lambda"] = nullptr;
    j["lambda_T"] = nullptr;
    j["stage_propellant_kg"] = nullptr;
    j["stage_structure_kg"] = nullptr;
    j["liftoff_mass_kg"] = nullptr;
    j["active_bounds"] = json::array();
    return j;
  }
  const auto& s = d.solution;
  j["lambda"] = s.lambda;
  j["lambda_T"] = s.lambda_T;
  j["stage_propellant_kg"] = d.masses.propellant_kg;
  j["stage_structure_kg"] = d.masses.structure_kg;
  j["stage_initial_mass_kg"] = d.masses.initial_mass_kg;
  j["liftoff_mass_kg"] = d.masses.liftoff_mass_kg;
  json active = json::array();
  for (int k : s.active_bounds) {
    active.push_back({{"stage", k + 1},
                      {"lambda", s.lambda[k]},
                      {"bound", "upper"},
                      {"bound_multiplier",
                       k < static_cast<int>(d.optimality.bound_multiplier.size()) ? d.optimality.bound_multiplier[k] : 0.0},
                      {"meaning", "stage " + std::to_string(k + 1) +
                                      " should not exist: the optimum gives it no mass"}});
  }
  j["active_bounds"] = active;
  json methods = json::object();
  for (const std::string& m : d.methods) {
    if (m == "sweep") {
      json sweep = method_json(d.sweep.solution);
      if (!d.sweep.levels.empty()) {
        sweep["grid_best_feasible_on_edge"] = d.sweep.levels.front().best_feasible_on_edge;
        sweep["levels"] = d.sweep.levels.size();
      }
      methods["sweep"] = sweep;
    } else if (m == "nlopt") {
      json nlopt = method_json(d.nlopt.solution);
      nlopt["full_problem"] = d.nlopt.full.brief_report();
      nlopt["full_problem_lambda"] = d.nlopt.full_lambda;
      if (!s.active_bounds.empty()) nlopt["reduced_problem"] = d.nlopt.reduced.brief_report();
      methods["nlopt"] = nlopt;
    } else if (m == "lagrange") {
      const auto& in = d.lagrange.interior;
      j["interior_stationary_point"] = {{"lambda", in.lambda}, {"lambda_T", in.lambda_T}, {"feasible", in.feasible}};
      methods["lagrange"] = method_json(d.lagrange.solution);
    }
  }
  j["methods"] = methods;
  j["max_method_difference"] = {{"lambda", d.max_lambda_difference}, {"lambda_T", d.max_lambda_T_difference}};
  j["optimality"] = {{"satisfied", d.optimality.satisfied},
                     {"delta_v_residual_mps", d.optimality.delta_v_residual_mps},
                     {"stationarity_residual", d.optimality.stationarity_residual},
                     {"multiplier_s_per_m", d.optimality.multiplier_s_per_m}};
  return j;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string fmt(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

int exit_code(const RunResults& results) {
  bool unreachable = false, failed = false;
  for (const DesignReport& d : results.designs) {
    if (d.status == Status::kUnreachable) unreachable = true;
    else if (d.status != Status::kConverged) failed = true;
  }
  if (failed) return driver::kExitFailed;
  if (unreachable) return driver::kExitNoSolution;
  return driver::kExitSolved;
}

json summary_json(const RunResults& r) {
  const int code = exit_code(r);
  // The status of the design that decides the exit code.
  std::string status = "converged";
  for (const DesignReport& d : r.designs) {
    const bool decides = code == driver::kExitFailed
                             ? d.status != Status::kConverged && d.status != Status::kUnreachable
                             : d.status == Status::kUnreachable;
    if (decides) {
      status = libopt::to_string(d.status);
      break;
    }
  }
  json tradeoff = json::array();
  const auto& t = r.tradeoff;
  const std::vector<double> m0 = t.vehicle.initial_mass_kg(), mf = t.vehicle.final_mass_kg();
  for (std::size_t k = 0; k < t.vehicle.stages(); ++k) {
    tradeoff.push_back({{"k", k},
                        {"exhaust_velocity_mps", t.vehicle.exhaust_velocity_mps[k]},
                        {"initial_mass_kg", m0[k]},
                        {"final_mass_kg", mf[k]},
                        {"dmL_dms", t.closed_form.dmL_dms[k]},
                        {"dmL_dmp", t.closed_form.dmL_dmp[k]},
                        {"dmL_dms_autodiff", t.autodiff.dmL_dms[k]},
                        {"dmL_dmp_autodiff", t.autodiff.dmL_dmp[k]}});
  }
  json designs = json::array();
  for (const DesignReport& d : r.designs) designs.push_back(design_json(d));
  return {{"status", status},
          {"tradeoff", tradeoff},
          {"tradeoff_check",
           {{"payload_kg", t.vehicle.payload_kg},
            {"delta_v_mps", t.delta_v_mps},
            {"max_closed_form_vs_autodiff", t.max_autodiff_difference}}},
          {"designs", designs},
          {"wall_time_s", r.wall_time_s}};
}

std::vector<driver::PlotFigure> add_sweep_tables(const RunResults& results, driver::OutputFiles& files) {
  driver::PlotFigure figure;
  figure.png = "lambda_T_sweep.png";
  figure.title = "Total payload ratio over the alpha sweep";
  figure.columns = 2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const DesignReport& d : results.designs) {
    for (std::size_t level = 0; level < d.sweep.levels.size(); ++level) {
      const auto& l = d.sweep.levels[level];
      if (l.samples.empty() || l.samples.front().alpha.empty()) continue;  // one stage: nothing swept
      // Profile over α_2: the best λ_T over the remaining α at each α_2.
      std::map<double, std::pair<double, double>> profile;  // α_2 → (best, best feasible)
      for (const auto& s : l.samples) {
        auto it = profile.emplace(s.alpha.front(), std::make_pair(0.0, nan)).first;
        it->second.first = std::max(it->second.first, s.lambda_T);
        if (s.feasible && !(it->second.second >= s.lambda_T)) it->second.second = s.lambda_T;
      }
      driver::CsvTable table({"log10_alpha_2", "alpha_2", "lambda_T", "lambda_T_feasible"});
      for (const auto& [alpha, best] : profile) {
        table.add_row({std::log10(alpha), alpha, best.first, best.second});
      }
      const std::string csv = "sweep_" + d.design.name + (level ? "_reduced" + std::to_string(level) : "") + ".csv";
      files.add_csv(csv, table);
      driver::PlotPanel panel;
      panel.csv = csv;
      panel.x = "log10_alpha_2";
      panel.y = {"lambda_T", "lambda_T_feasible"};
      std::string stages;
      for (int k : l.stages) stages += (stages.empty() ? "" : ",") + std::to_string(k + 1);
      panel.title = d.design.name + " (stages " + stages + ")";
      panel.xlabel = "log10 alpha_2 = log10(lambda_2 / lambda_1)";
      panel.ylabel = "lambda_T";
      figure.panels.push_back(panel);
    }
  }
  if (figure.panels.empty()) return {};
  return {figure};
}

std::vector<std::string> report_lines(const RunResults& r) {
  std::vector<std::string> lines;
  lines.push_back("Trade-off at constant delta-v (" + fmt("%.1f", r.tradeoff.delta_v_mps) + " m/s, payload " +
                  fmt("%.4f", r.tradeoff.vehicle.payload_kg) + " kg):");
  lines.push_back("  k   dmL/dms      dmL/dmp      (AD - closed form: max " +
                  fmt("%.1e", r.tradeoff.max_autodiff_difference) + ")");
  for (std::size_t k = 0; k < r.tradeoff.vehicle.stages(); ++k) {
    lines.push_back("  " + std::to_string(k) + "  " + fmt("%11.6f", r.tradeoff.closed_form.dmL_dms[k]) + "  " +
                    fmt("%11.6f", r.tradeoff.closed_form.dmL_dmp[k]));
  }
  for (const DesignReport& d : r.designs) {
    lines.push_back("Design " + d.design.name + ": " + libopt::to_string(d.status) +
                    (d.message.empty() ? "" : " (" + d.message + ")"));
    if (d.status == Status::kUnreachable || d.status == Status::kInvalidInput) continue;
    const auto& s = d.solution;
    for (std::size_t k = 0; k < s.lambda.size(); ++k) {
      lines.push_back("  stage " + std::to_string(k + 1) + ": lambda " + fmt("%.8f", s.lambda[k]) +
                      ", propellant " + fmt("%.1f", d.masses.propellant_kg[k]) + " kg, structure " +
                      fmt("%.1f", d.masses.structure_kg[k]) + " kg" +
                      (s.lambda[k] == 1.0 ? "  (bound active: stage should not exist)" : ""));
    }
    lines.push_back("  lambda_T " + fmt("%.8f", s.lambda_T) + ", lift-off mass " +
                    fmt("%.1f", d.masses.liftoff_mass_kg) + " kg; " + join(d.methods) + " agree to " +
                    fmt("%.1e", d.max_lambda_difference));
  }
  return lines;
}

}  // namespace stage_mass_driver
