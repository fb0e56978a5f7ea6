#pragma once
// One measured row of the harness and its three renderings: a Markdown
// table line (stdout), a JSON object and a CSV line with the same keys
// (benchmarks/README.md lists them).
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cases.h"

namespace bench {

struct Timing {
  double median_s = 0.0, min_s = 0.0, max_s = 0.0;
};

// Medians over the timed runs of where a direct solve's time went
// (Outcome::evaluation_s, ipopt_s, mesh_s) and of the rest of each run's
// time (other_s: setup, result assembly, verification, indirect stages);
// NaN for rows without a direct solve.
struct TimeSplit {
  double evaluation_s = NAN, ipopt_s = NAN, mesh_s = NAN, other_s = NAN;
};

struct Row {
  std::string problem, method, reference;
  int threads = 1;
  Timing time;
  TimeSplit split;
  Outcome outcome;         // of the last timed run
  bool identical_runs = true;  // every run (and the 1-thread row) gave the same answer
  // NaN where not applicable (null in JSON, empty in CSV, "–" in the table).
  double speedup = 0.0, efficiency = 0.0;  // against 1 thread of the same problem/method
  double agreement = 0.0;                  // |J − J_ref| / |J_ref|
};

std::string markdown_header();
std::string markdown_row(const Row& row);
nlohmann::json json_row(const Row& row);
std::string csv_header();
std::string csv_row(const Row& row);

}  // namespace bench
