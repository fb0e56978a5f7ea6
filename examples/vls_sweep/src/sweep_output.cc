#include "sweep_output.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

namespace vls_sweep {

using nlohmann::json;

namespace {

// Round-trip precision, so that two runs compare exactly; NaN as "nan".
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string sweep_csv(const Ledger& ledger) {
  std::string csv =
      "index,altitude_km,inclination_deg,status,verified,start,warm_used,method,final_mass_kg,margin_kg,"
      "final_time_s,launch_azimuth_deg,inclination_achieved_deg,resim_radius_m,resim_speed_mps,"
      "hamiltonian_max_abs,closest_miss_radius_m,closest_miss_speed_mps,closest_miss_inclination_deg,"
      "closest_mass_kg,iterations,solves,rank,wall_time_s,message\n";
  for (const auto& [p, r] : ledger.records()) {
    csv += std::to_string(r.index) + "," + num(r.altitude_km) + "," + num(r.inclination_deg) + "," + r.status +
           "," + (r.verified ? "1" : "0") + "," + r.start + "," + (r.warm_used ? "1" : "0") + "," +
           (r.method.empty() ? "-" : r.method) + "," + num(r.final_mass_kg) + "," + num(r.margin_kg) + "," +
           num(r.final_time_s) + "," + num(r.launch_azimuth_deg) + "," + num(r.inclination_achieved_deg) + "," +
           num(r.resim_radius_m) + "," + num(r.resim_speed_mps) + "," + num(r.hamiltonian_max_abs) + "," +
           num(r.closest_miss_radius_m) + "," + num(r.closest_miss_speed_mps) + "," +
           num(r.closest_miss_inclination_deg) + "," + num(r.closest_mass_kg) + "," +
           std::to_string(r.iterations) + "," + std::to_string(r.solves) + "," + std::to_string(r.rank) + "," +
           num(r.wall_time_s) + "," + quoted(r.message) + "\n";
  }
  return csv;
}

json sweep_summary(const SweepSettings& settings, const Ledger& ledger, const RunStats& stats,
                   const std::string& checkpoint) {
  std::map<std::string, int> counts = {{"converged", 0}, {"unverified", 0}, {"unreachable", 0}, {"failed", 0}};
  double point_time = 0.0, best = NAN, worst = NAN;
  int warm = 0;
  for (const auto& [p, r] : ledger.records()) {
    ++counts[r.status];
    point_time += r.wall_time_s;
    if (r.warm_used) ++warm;
    if (r.verified && std::isfinite(r.margin_kg)) {
      best = std::isnan(best) ? r.margin_kg : std::max(best, r.margin_kg);
      worst = std::isnan(worst) ? r.margin_kg : std::min(worst, r.margin_kg);
    }
  }
  const int total = settings.grid.size();
  const int done = ledger.num_done();
  json s = {{"settings", settings.identity()},
            {"points", total},
            {"done", done},
            {"complete", stats.complete},
            {"counts", counts},
            {"fraction_solved", done ? double(counts["converged"] + counts["unverified"]) / done : 0.0},
            {"fraction_verified", done ? double(counts["converged"]) / done : 0.0},
            {"fraction_unreachable", done ? double(counts["unreachable"]) / done : 0.0},
            {"warm_started", warm},
            {"margin_kg_range", {std::isnan(worst) ? json(nullptr) : json(worst), std::isnan(best) ? json(nullptr) : json(best)}},
            {"this_run",
             {{"ranks", stats.ranks},
              {"points_solved", stats.solved_here},
              {"points_from_checkpoint", ledger.num_loaded()},
              {"wall_time_s", stats.wall_time_s}}},
            {"sum_of_point_wall_times_s", point_time},
            {"checkpoint", checkpoint},
            {"files", {"sweep.csv", "summary.json", "margin_map.png"}}};
  if (!stats.complete)
    s["incomplete"] = "stopped before every point was solved: run the same command again to resume";
  return s;
}

std::string render_margin_map(const std::string& directory, const std::string& title) {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("LIBOPT_SWEEP_PLOT_SCRIPT")) candidates.push_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back((exe.parent_path() / "plot_sweep.py").string());  // build tree
    candidates.push_back((exe.parent_path() / VLS_SWEEP_PLOT_FROM_BINDIR).lexically_normal().string());
  }
  std::string script;
  for (const std::string& c : candidates)
    if (fs::exists(c)) {
      script = c;
      break;
    }
  if (script.empty()) return "plot_sweep.py not found (set LIBOPT_SWEEP_PLOT_SCRIPT)";
  const char* py_env = std::getenv("LIBOPT_PYTHON");
  const std::string python = py_env ? py_env : (fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  const std::string command = python + " " + shell_quote(script) + " " +
                              shell_quote((fs::path(directory) / "sweep.csv").string()) + " " +
                              shell_quote((fs::path(directory) / "margin_map.png").string()) + " " +
                              shell_quote(title) + " >/dev/null 2>&1";
  const int rc = std::system(command.c_str());
  if (rc != 0) return "python3/matplotlib failed (exit " + std::to_string(rc) + "); no map drawn";
  return "";
}

}  // namespace vls_sweep
