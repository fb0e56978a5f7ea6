// libopt_bench: which method wins on which problem, whether the methods
// agree, and how the toolkit's speed moves over time. Every case runs once
// to warm up (not with --quick), then --repeat times; the table gives the median, min and max
// wall time, iterations, evaluation counts, objective, its agreement with
// the problem's reference method and the residual, and the speed-up and
// efficiency of each thread count against one thread measured in the same
// run. See benchmarks/README.md.
//
//   libopt_bench [--quick] [--threads 1,2] [--repeat 5] [--problems a,b] [--output DIR]
//                [--ipopt-option NAME=VALUE ...] [--direct-nodes N] [--return-freed-memory]
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cases.h"
#include "core_latency.h"
#include "driver/cli.h"
#include "driver/output.h"
#include "libopt/freed_memory.h"
#include "report.h"

namespace {

double median_of_sorted(const std::vector<double>& v) {
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return median_of_sorted(v);
}

// The same answer from every run (the solvers are deterministic, whatever
// the thread count); a difference means a bug, so it is reported.
bool same_answer(const bench::Outcome& a, const bench::Outcome& b) {
  return a.converged == b.converged && a.iterations == b.iterations && a.objective == b.objective &&
         a.function_evaluations == b.function_evaluations &&
         a.jacobian_evaluations == b.jacobian_evaluations;
}

// `warmup` untimed runs (caches, lazy initialisation, page faults), then
// `repeat` timed runs.
bench::Row measure(const bench::Case& c, int warmup, int repeat) {
  bench::Row row;
  row.problem = c.problem;
  row.method = c.method;
  row.threads = c.threads;
  row.reference = c.reference;
  std::vector<bench::Outcome> outcomes;
  for (int i = 0; i < warmup; ++i) outcomes.push_back(c.run());
  std::vector<double> times, evaluation, ipopt, mesh, other;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    outcomes.push_back(c.run());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bench::Outcome& o = outcomes.back();
    times.push_back(o.self_timed_s >= 0.0 ? o.self_timed_s : wall);
    if (!std::isnan(o.evaluation_s)) {
      evaluation.push_back(o.evaluation_s);
      ipopt.push_back(o.ipopt_s);
      mesh.push_back(o.mesh_s);
      other.push_back(times.back() - o.evaluation_s - o.ipopt_s - o.mesh_s);
    }
  }
  row.outcome = outcomes.back();
  for (const bench::Outcome& o : outcomes) row.identical_runs = row.identical_runs && same_answer(o, row.outcome);
  std::sort(times.begin(), times.end());
  row.time = {median_of_sorted(times), times.front(), times.back()};
  // Each part's own median (the parts of one run need not sum to its total).
  if (evaluation.size() == times.size())
    row.split = {median(evaluation), median(ipopt), median(mesh), median(other)};
  return row;
}

// Speed-ups against the 1-thread row, agreement against the reference row,
// from the rows measured so far (a problem's reference comes first). A
// multi-threaded row must also give the 1-thread row's answer exactly
// (shooting's guarantee), else it is not identical_runs.
class Comparisons {
 public:
  void complete(bench::Row& row, const std::string& key) {
    if (row.threads == 1) one_thread_.insert({key, row});
    const auto base = one_thread_.find(key);
    row.speedup = base != one_thread_.end() ? base->second.time.median_s / row.time.median_s : NAN;
    row.efficiency = row.speedup / row.threads;
    if (base != one_thread_.end())
      row.identical_runs = row.identical_runs && same_answer(base->second.outcome, row.outcome);
    if (key == row.reference && row.outcome.converged && !reference_.count(key))
      reference_[key] = row.outcome.objective;
    const auto ref = reference_.find(row.reference);
    row.agreement = ref != reference_.end() && row.outcome.converged
                        ? std::fabs(row.outcome.objective - ref->second) / std::fabs(ref->second)
                        : NAN;
  }

 private:
  std::map<std::string, bench::Row> one_thread_;
  std::map<std::string, double> reference_;
};

// The cases of the named problems (all when none is named). An unknown
// name is a usage error (exit 2), not an empty run.
std::vector<bench::Case> selected(std::vector<bench::Case> cases, const std::vector<std::string>& problems) {
  if (problems.empty()) return cases;
  std::vector<std::string> known;  // in case order
  for (const bench::Case& c : cases)
    if (std::find(known.begin(), known.end(), c.problem) == known.end()) known.push_back(c.problem);
  for (const std::string& p : problems) {
    if (std::find(known.begin(), known.end(), p) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("--problems: no problem '" + p + "' in this configuration (known: " + list + ")");
  }
  std::vector<bench::Case> out;
  for (bench::Case& c : cases)
    if (std::find(problems.begin(), problems.end(), c.problem) != problems.end()) out.push_back(std::move(c));
  return out;
}

std::vector<int> all_core_counts() {
  std::vector<int> t;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i <= cores; ++i) t.push_back(i);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"libopt benchmark harness"};
  bool quick = false;
  int repeat = 5;
  std::vector<int> threads;
  std::vector<std::string> problems;
  std::string output = "bench-out";
  std::vector<std::string> ipopt_options;
  int direct_nodes = 0;
  bool return_freed_memory = false;
  app.add_flag("--quick", quick, "tiny configuration (smoke test): cheap cases, no warm-up, at most 2 timed runs");
  app.add_option("--threads", threads, "thread counts for multiple shooting, collocation and the direct rows' evaluations (default 1..all cores)")
      ->delimiter(',')
      ->check(CLI::Range(1, 256));
  app.add_option("--repeat", repeat, "timed runs per case (after one warm-up)")->check(CLI::Range(1, 1000));
  app.add_option("--problems", problems, "run only these problems (default: all)")->delimiter(',');
  app.add_option("--output", output, "directory for results.json and results.csv");
  app.add_option("--ipopt-option", ipopt_options,
                 "NAME=VALUE for every direct solve (repeatable; to compare settings in one run)");
  app.add_option("--direct-nodes", direct_nodes, "first mesh of every direct solve (default DirectOptions::nodes)")
      ->check(CLI::Range(2, 100000));
  app.add_flag("--return-freed-memory", return_freed_memory,
               "leave glibc's malloc at its defaults (freed memory returned to the system), "
               "for this process and the SciPy child, instead of libopt::keep_freed_memory()");
  return driver::run_driver(app, argc, argv, [&]() -> int {
    // As the drivers do (libopt/freed_memory.h). The SciPy child gets the
    // same two settings through glibc's environment variables, so both
    // sides of the comparison run on the same allocator settings.
    libopt::FreedMemoryReport kept;
    if (!return_freed_memory) {
      kept = libopt::keep_freed_memory();
      if (kept.applied) {
        setenv("MALLOC_MMAP_THRESHOLD_", std::to_string(kept.mmap_threshold_bytes).c_str(), 1);
        setenv("MALLOC_TRIM_THRESHOLD_", std::to_string(kept.trim_threshold_bytes).c_str(), 1);
      }
    }
    bench::set_direct_overrides(ipopt_options, direct_nodes);
    if (threads.empty()) threads = all_core_counts();
    // Ascending, so the 1-thread row a speed-up is measured against comes first.
    std::sort(threads.begin(), threads.end());
    threads.erase(std::unique(threads.begin(), threads.end()), threads.end());
    // --quick is a smoke test, not a measurement: no warm-up, at most 2 runs
    // (the test suite runs it under the sanitizers).
    const int warmup = quick ? 0 : 1;
    if (quick) repeat = std::min(repeat, 2);
    const std::vector<bench::Case> cases = selected(bench::all_cases(threads, quick), problems);
    // Where the cores are (core_latency.h): a fact about this run's machine.
    const double round_trip_ns = quick ? NAN : bench::core_round_trip_ns();
    if (std::isfinite(round_trip_ns))
      std::fprintf(stderr, "core-to-core round trip: %.0f ns\n", round_trip_ns);
    nlohmann::json rows = nlohmann::json::array();
    std::string csv = bench::csv_header();
    std::ostringstream failures;
    Comparisons comparisons;
    std::fputs(bench::markdown_header().c_str(), stdout);
    for (const bench::Case& c : cases) {
      bench::Row row = measure(c, warmup, repeat);
      comparisons.complete(row, c.key());
      std::fputs(bench::markdown_row(row).c_str(), stdout);
      std::fflush(stdout);
      if (!row.outcome.converged)
        failures << c.key() << " (" << c.threads << " threads): " << row.outcome.message << "\n";
      if (!row.identical_runs)
        failures << c.key() << " (" << c.threads << " threads): runs differ (from each other or from 1 thread)\n";
      rows.push_back(bench::json_row(row));
      csv += bench::csv_row(row);
    }
    driver::OutputFiles files(output);
    files.add_json("results.json", {{"repeat", repeat},
                                    {"warmup_runs", warmup},
                                    {"quick", quick},
                                    {"freed_memory_kept", kept.applied},
                                    {"hardware_threads", std::thread::hardware_concurrency()},
                                    {"core_round_trip_ns", std::isfinite(round_trip_ns)
                                                               ? nlohmann::json(round_trip_ns)
                                                               : nlohmann::json()},
                                    {"results", rows}});
    files.add("results.csv", csv);
    files.commit();
    if (!failures.str().empty()) std::fprintf(stderr, "\n%s", failures.str().c_str());
    return failures.str().empty() ? driver::kExitSolved : driver::kExitFailed;
  });
}
