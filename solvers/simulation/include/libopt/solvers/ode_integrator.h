#pragma once
// Generic initial-value integration of x' = f(t, x) with SUNDIALS CVODES.
//
//   libopt::OdeOptions options;           // rtol 1e-10, atol 1e-12, Adams
//   auto result = libopt::integrate(rhs, 0.0, x0, {0.0, 1.0, 2.0}, options);
//   if (!libopt::succeeded(result.status)) report(result.message);
//
// Every call owns its own SUNDIALS context and memory: concurrent calls from
// different threads are safe (the right-hand side must be safe too). Nothing
// is printed; CVODES' own error messages end up in OdeResult::message.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "libopt/status.h"

namespace libopt {

// Right-hand side: fills dxdt (already sized like x) and returns true, or
// returns false when f cannot be evaluated at (t, x) — CVODES then retries
// with a smaller step and gives up with kIntegratorFailure if that persists.
// A NaN/Inf in dxdt stops the integration with kNanDetected.
using OdeRhs = std::function<bool(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt)>;

struct OdeOptions {
  double rtol = 1e-10;     // relative tolerance
  double atol = 1e-12;     // absolute tolerance, every component
  long max_steps = 100000; // internal steps allowed for the whole integration
  double max_step = 0;     // largest internal step (0: no limit)
  bool stiff = false;      // BDF (stiff) instead of Adams–Moulton (non-stiff)
  // Times where f is not smooth (table breakpoints, switching, staging).
  // The integrator stops exactly there and restarts, instead of stepping
  // across the kink; times outside the integration interval are ignored.
  std::vector<double> discontinuities;

  // True if every option is in range; otherwise fills `why` (if given).
  bool validate(std::string* why = nullptr) const;
};

struct OdeResult {
  Status status = Status::kInvalidInput;  // kConverged, kIntegratorFailure, kNanDetected, kInvalidInput
  std::string message;                    // empty on success, else what failed and where
  std::vector<double> times;              // output times reached (all of them on success)
  std::vector<Eigen::VectorXd> states;    // x at each of `times`
  long steps = 0;                         // internal CVODES steps taken
  long rhs_evaluations = 0;               // calls of f (including Jacobian differencing)

  // One line: status, steps, last time reached.
  std::string brief_report() const;
};

// Integrates from (t0, x0) and returns x at every output time. output_times
// must be non-empty and strictly monotone, all on one side of t0 (backward
// integration is allowed); an output time equal to t0 returns x0. Invalid
// input is reported as kInvalidInput (nothing thrown, nothing integrated).
OdeResult integrate(const OdeRhs& rhs, double t0, const Eigen::VectorXd& x0,
                    const std::vector<double>& output_times, const OdeOptions& options = OdeOptions());

}  // namespace libopt
