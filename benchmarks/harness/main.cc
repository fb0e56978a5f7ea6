// libopt_bench: which method wins on which problem, and how the toolkit's
// speed moves over time. Every case runs once to warm up, then --repeat
// times; the table gives the median, min and max wall time, iterations,
// objective and residual, and the speed-up of each thread count against one
// thread measured in the same run.
//
//   libopt_bench [--quick] [--threads 1,2] [--repeat 5] [--output DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <map>
#include <thread>

#include "cases.h"
#include "driver/cli.h"
#include "driver/output.h"

int main(int argc, char** argv) {
  CLI::App app{"libopt benchmark harness"};
  bool quick = false;
  int repeat = 5;
  std::vector<int> threads;
  std::string output = "bench-out";
  app.add_flag("--quick", quick, "tiny configuration (smoke test)");
  app.add_option("--threads", threads, "thread counts for multiple shooting (default 1..all cores)")
      ->delimiter(',')
      ->check(CLI::Range(1, 256));
  app.add_option("--repeat", repeat, "timed runs per case (after one warm-up)")->check(CLI::Range(1, 1000));
  app.add_option("--output", output, "directory for results.json and results.csv");
  return driver::run_driver(app, argc, argv, [&]() -> int {
    if (threads.empty()) {
      const int cores = std::max(1u, std::thread::hardware_concurrency());
      for (int t = 1; t <= cores; ++t) threads.push_back(t);
    }
    if (quick) repeat = std::min(repeat, 2);
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream csv_text;
    csv_text << "problem,method,threads,median_s,min_s,max_s,iterations,objective,max_residual,converged\n";
    std::printf("| problem | method | threads | median (s) | min (s) | max (s) | speed-up | iterations | objective | max residual |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    std::map<std::string, double> one_thread;
    bool all_converged = true;
    for (const bench::Case& c : bench::all_cases(threads, quick)) {
      bench::Outcome out = c.run();  // warm-up
      std::vector<double> times;
      for (int i = 0; i < repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        out = c.run();
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::sort(times.begin(), times.end());
      const double median = times.size() % 2 ? times[times.size() / 2]
                                             : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
      const std::string key = c.problem + "/" + c.method;
      if (c.threads == 1) one_thread[key] = median;
      const double speedup = one_thread.count(key) ? one_thread[key] / median : NAN;
      all_converged = all_converged && out.converged;
      std::printf("| %s | %s | %d | %.4f | %.4f | %.4f | %.2f | %d | %.10g | %.1e |%s\n", c.problem.c_str(),
                  c.method.c_str(), c.threads, median, times.front(), times.back(), speedup, out.iterations,
                  out.objective, out.max_residual, out.converged ? "" : " NOT CONVERGED");
      std::fflush(stdout);
      rows.push_back({{"problem", c.problem}, {"method", c.method}, {"threads", c.threads},
                      {"median_s", median}, {"min_s", times.front()}, {"max_s", times.back()},
                      {"iterations", out.iterations}, {"objective", out.objective},
                      {"max_residual", out.max_residual}, {"converged", out.converged},
                      {"speedup_vs_1_thread", std::isnan(speedup) ? nlohmann::json(nullptr) : nlohmann::json(speedup)}});
      char line[512];
      std::snprintf(line, sizeof line, "%s,%s,%d,%.6g,%.6g,%.6g,%d,%.12g,%.3e,%d\n", c.problem.c_str(),
                    c.method.c_str(), c.threads, median, times.front(), times.back(), out.iterations,
                    out.objective, out.max_residual, out.converged ? 1 : 0);
      csv_text << line;
    }
    driver::OutputFiles files(output);
    files.add_json("results.json", {{"repeat", repeat}, {"hardware_threads", std::thread::hardware_concurrency()},
                                    {"results", rows}});
    files.add("results.csv", csv_text.str());
    files.commit();
    return all_converged ? driver::kExitSolved : driver::kExitFailed;
  });
}
