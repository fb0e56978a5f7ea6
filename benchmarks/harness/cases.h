#pragma once
// One benchmark case: a (problem, method, threads) triple that solves once
// per call and reports what it found.
#include <functional>
#include <string>
#include <vector>

namespace bench {

struct Outcome {
  bool converged = false;
  int iterations = 0;
  double objective = 0.0;     // the physical objective (r_f, final mass, cost)
  double max_residual = 0.0;  // boundary / matching residual, scaled
};

struct Case {
  std::string problem, method;
  int threads = 1;
  std::function<Outcome()> run;
};

// Every applicable (problem, method) pair; shooting once per thread count.
std::vector<Case> all_cases(const std::vector<int>& threads, bool quick);

}  // namespace bench
