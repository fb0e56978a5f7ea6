#pragma once
// One benchmark case: a (problem, method, threads) triple that solves once
// per call and reports what it found. The cases reuse the problem and
// solver APIs (and the drivers' case libraries) and add nothing numerical.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bench {

// A count the method does not have (null in JSON, empty in CSV).
constexpr std::int64_t kNotCounted = -1;

struct Outcome {
  bool converged = false;
  std::string message;                    // the solver's message when not converged
  std::int64_t iterations = kNotCounted;  // Newton / Ipopt iterations; none for closed forms
  double objective = 0.0;     // the physical objective (r_f, final mass, cost, λ_T)
  double max_residual = 0.0;  // boundary / matching / constraint residual, scaled
  // What the back-end counts (see benchmarks/README.md): pointwise MPBVP
  // right-hand sides for collocation and shooting, whole NLP constraint
  // evaluations for direct; Jacobians of the Newton system or of the NLP.
  std::int64_t function_evaluations = kNotCounted;
  std::int64_t jacobian_evaluations = kNotCounted;
  std::int64_t hessian_evaluations = kNotCounted;  // direct (Ipopt) only
  // External baselines time themselves (without interpreter start-up):
  // when set (≥ 0) the harness takes this instead of its own clock.
  double self_timed_s = -1.0;
};

struct Case {
  std::string problem, method;
  int threads = 1;
  // "problem/method" of the row this one's objective is compared with
  // (the row itself for a problem's reference method).
  std::string reference;
  std::function<Outcome()> run;
  std::string key() const { return problem + "/" + method; }
};

// The cases of each problem family, each problem's reference method first.
std::vector<Case> orbit_cases(const std::vector<int>& threads, bool quick);
std::vector<Case> lq_cases(bool quick);
std::vector<Case> staging_cases(bool quick);
std::vector<Case> vls_cases(const std::vector<int>& threads);
// The SciPy baseline (benchmarks/scipy) when a python3 with SciPy exists.
std::vector<Case> scipy_cases();

// Every applicable (problem, method) pair, each problem's reference method
// first; shooting once per thread count. `quick` keeps the cheap cases only
// (a few seconds in total, also under the sanitizers).
std::vector<Case> all_cases(const std::vector<int>& threads, bool quick);

}  // namespace bench
