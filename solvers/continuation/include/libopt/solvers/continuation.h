#pragma once
// Continuation (homotopy): deforms a solved problem into a target one.
//
// The user supplies a family s ↦ MPBVP(s), s ∈ [s_start, s_end] (one or
// many problem parameters moved together along s: vehicle data, boundary
// values, model terms), and a corrector (any MPBVP back-end). From the
// solution at s_start the continuation steps towards s_end: each step's
// guess comes from a predictor (the last solution, or the secant through
// the last two), the corrector converges it, the step grows after an easy
// success and is cut after a failure; when it falls below its minimum the
// run stops with kStepUnderflow and reports the last parameter reached.
// Nothing is tuned per problem: the step controls itself.

#include <functional>
#include <memory>
#include <string>

#include "libopt/mpbvp.h"
#include "libopt/status.h"

namespace libopt {

// What a corrector reports back (collocation, shooting, ... adapt to it).
struct CorrectorResult {
  Status status = Status::kSolverFailure;
  std::string message;
  MpbvpSolution solution;
  int iterations = 0;
};

using MpbvpFamily = std::function<std::shared_ptr<const Mpbvp>(double s)>;
using Corrector = std::function<CorrectorResult(const Mpbvp& problem, const MpbvpSolution& guess)>;

struct ContinuationProgress {
  double s = 0.0;         // parameter tried
  double step = 0.0;      // step that led to it
  bool accepted = false;
  int iterations = 0;     // corrector iterations of this try
  std::string message;    // corrector message
  const MpbvpSolution* solution = nullptr;  // the converged solution when accepted
};

struct ContinuationOptions {
  double initial_step = 0.1;   // in units of s
  double min_step = 1e-6;
  double max_step = 1.0;
  double growth = 2.0;         // step factor after a success
  double cut = 0.5;            // step factor after a failure
  // A success with more corrector iterations than this does not grow the step.
  int easy_iterations = 8;
  int max_steps = 500;         // accepted + rejected
  bool secant_predictor = true;
  // Called after every try; returning false stops the run (kUserAbort).
  std::function<bool(const ContinuationProgress&)> progress;
  bool validate(std::string* why) const;
};

struct ContinuationSummary {
  Status status = Status::kSolverFailure;
  std::string message;
  double s_reached = 0.0;   // last parameter with a converged solution
  int accepted_steps = 0;
  int rejected_steps = 0;
  int corrector_iterations = 0;
  double wall_time_s = 0.0;
  std::string brief_report() const;
};

struct ContinuationResult {
  MpbvpSolution solution;           // at s_reached
  ContinuationSummary summary;
};

// Continues from `start` (a solution, or a guess the corrector converges
// first, at s_start) to s_end.
ContinuationResult continue_solution(const MpbvpFamily& family, const Corrector& corrector,
                                     const MpbvpSolution& start, double s_start, double s_end,
                                     const ContinuationOptions& options = {});

}  // namespace libopt
