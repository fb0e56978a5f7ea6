#include "report.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace bench {

namespace {

using Json = nlohmann::json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json count(std::int64_t n) { return n == kNotCounted ? Json(nullptr) : Json(n); }

// The keys of results.json and the columns of results.csv, in order (the
// first nine are the issue's; later ones were added, never reordered).
std::vector<std::pair<std::string, Json>> fields(const Row& r) {
  const Outcome& o = r.outcome;
  return {
      {"problem", r.problem},
      {"method", r.method},
      {"threads", r.threads},
      {"median_s", r.time.median_s},
      {"min_s", r.time.min_s},
      {"max_s", r.time.max_s},
      {"iterations", count(o.iterations)},
      {"objective", number(o.objective)},
      {"max_residual", number(o.max_residual)},
      {"converged", o.converged},
      {"speedup_vs_1_thread", number(r.speedup)},
      {"efficiency", number(r.efficiency)},
      {"function_evaluations", count(o.function_evaluations)},
      {"jacobian_evaluations", count(o.jacobian_evaluations)},
      {"hessian_evaluations", count(o.hessian_evaluations)},
      {"reference", r.reference},
      {"agreement", number(r.agreement)},
      {"identical_runs", r.identical_runs},
      {"evaluation_s", number(r.split.evaluation_s)},
      {"ipopt_s", number(r.split.ipopt_s)},
      {"mesh_s", number(r.split.mesh_s)},
      {"other_s", number(r.split.other_s)},
  };
}

std::string csv_cell(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_string()) return v.get<std::string>();  // names only: no commas or quotes
  return v.dump();
}

std::string format(const char* f, double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string format_count(std::int64_t n) { return n == kNotCounted ? "–" : std::to_string(n); }

}  // namespace

std::string markdown_header() {
  return "| problem | method | threads | median (s) | min (s) | max (s) | speed-up | efficiency | "
         "iterations | f evals | J evals | objective | agreement | max residual | "
         "eval (s) | Ipopt (s) | mesh (s) | other (s) |\n"
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
}

std::string markdown_row(const Row& r) {
  const Outcome& o = r.outcome;
  std::string s = "| " + r.problem + " | " + r.method + " | " + std::to_string(r.threads) + " | " +
                  format("%.4g", r.time.median_s) + " | " + format("%.4g", r.time.min_s) + " | " +
                  format("%.4g", r.time.max_s) + " | " + format("%.2f", r.speedup) + " | " +
                  format("%.2f", r.efficiency) + " | " + format_count(o.iterations) + " | " +
                  format_count(o.function_evaluations) + " | " + format_count(o.jacobian_evaluations) +
                  " | " + format("%.10g", o.objective) + " | " + format("%.1e", r.agreement) + " | " +
                  format("%.1e", o.max_residual) + " | " + format("%.4g", r.split.evaluation_s) + " | " +
                  format("%.4g", r.split.ipopt_s) + " | " + format("%.4g", r.split.mesh_s) + " | " +
                  format("%.4g", r.split.other_s) + " |";
  if (!o.converged) s += " **not converged**";
  return s + "\n";
}

Json json_row(const Row& r) {
  Json j = Json::object();
  for (auto& [key, value] : fields(r)) j[key] = std::move(value);
  if (!r.outcome.converged) j["message"] = r.outcome.message;
  return j;
}

std::string csv_header() {
  std::string s;
  for (const auto& [key, value] : fields(Row())) s += (s.empty() ? "" : ",") + key;
  return s + "\n";
}

std::string csv_row(const Row& r) {
  std::string s;
  bool first = true;
  for (const auto& [key, value] : fields(r)) {
    s += (first ? "" : ",") + csv_cell(value);
    first = false;
  }
  return s + "\n";
}

}  // namespace bench
