#include "schedule.h"

#include <chrono>
#include <cstdio>

namespace vls_sweep {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string progress_line(const PointRecord& r, int done, int total) {
  char line[400];
  std::snprintf(line, sizeof line, "[%d/%d] #%d h %.1f km, i %.2f deg: %s", done, total, r.index, r.altitude_km,
                r.inclination_deg, r.status.c_str());
  std::string s = line;
  if (r.status == "converged" || r.status == "unverified") {
    std::snprintf(line, sizeof line, ", margin %.3f kg, t_f %.2f s", r.margin_kg, r.final_time_s);
    s += line;
  } else if (r.status == "unreachable") {
    std::snprintf(line, sizeof line, ", closest state misses by %.0f m, %.1f m/s", r.closest_miss_radius_m,
                  r.closest_miss_speed_mps);
    s += line;
  }
  std::snprintf(line, sizeof line, " (%s, %d solve%s, %.1f s, rank %d)", r.start.c_str(), r.solves,
                r.solves == 1 ? "" : "s", r.wall_time_s, r.rank);
  return s + line;
}

RunStats run_serial(const SweepSettings& settings, Ledger& ledger, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunStats stats;
  const int total = settings.grid.size();
  for (int p = 0; p < total; ++p) {
    if (ledger.done(p)) continue;
    if (options.max_points >= 0 && stats.solved_here >= options.max_points) break;
    const PointOutcome o = solve_point(settings, p, ledger.parent_solution(p), 0);
    ledger.add(o);
    ++stats.solved_here;
    if (options.say) options.say(progress_line(o.record, ledger.num_done(), total));
  }
  stats.complete = ledger.num_done() == total;
  stats.wall_time_s = since(t0);
  return stats;
}

}  // namespace vls_sweep
