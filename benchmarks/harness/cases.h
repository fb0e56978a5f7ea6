#pragma once
// One benchmark case: a (problem, method, threads) triple that solves once
// per call and reports what it found. The cases reuse the problem and
// solver APIs (and the drivers' case libraries) and add nothing numerical.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "libopt/solvers/direct.h"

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
  // Rows with a direct solve: where its time went (DirectSummary's split,
  // summed over the direct solves of the row), s; NaN elsewhere.
  double evaluation_s = std::numeric_limits<double>::quiet_NaN();  // NLP callbacks
  double ipopt_s = std::numeric_limits<double>::quiet_NaN();       // Ipopt itself
  double mesh_s = std::numeric_limits<double>::quiet_NaN();        // error estimates, refinement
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
std::vector<Case> vls3d_cases(const std::vector<int>& threads);
// The SciPy baseline (benchmarks/scipy) when a python3 with SciPy exists.
std::vector<Case> scipy_cases();

// The options of every direct solve of the harness (orbit, LQ, VLS, 3-D
// VLS): DirectOptions' defaults with the overrides of set_direct_overrides,
// evaluating on `threads` threads (DirectOptions::threads).
libopt::DirectOptions direct_options(int threads = 1);
// --ipopt-option NAME=VALUE (an integer value as an integer option, a real
// number — with a '.' or an exponent — as a numeric one, anything else as
// a string) and --direct-nodes N (first mesh; 0 keeps the default), so
// that settings can be compared in one run on one machine. Throws
// std::invalid_argument for an entry without '='.
void set_direct_overrides(const std::vector<std::string>& ipopt_options, int nodes);

// Every applicable (problem, method) pair, each problem's reference method
// first; shooting, and the direct rows of the orbit, VLS and 3-D VLS, once
// per thread count. `quick` keeps the cheap cases only
// (a few seconds in total, also under the sanitizers).
std::vector<Case> all_cases(const std::vector<int>& threads, bool quick);

}  // namespace bench
