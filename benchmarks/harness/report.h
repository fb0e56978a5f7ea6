#pragma once
// One measured row of the harness and its three renderings: a Markdown
// table line (stdout), a JSON object and a CSV line with the same keys
// (benchmarks/README.md lists them).
#include <string>

#include <nlohmann/json.hpp>

#include "cases.h"

namespace bench {

struct Timing {
  double median_s = 0.0, min_s = 0.0, max_s = 0.0;
};

struct Row {
  std::string problem, method, reference;
  int threads = 1;
  Timing time;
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
