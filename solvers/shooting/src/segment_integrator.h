#pragma once
// One shooting segment integrated by CVODES, with forward sensitivities.
// Private to libopt::shooting (SUNDIALS types appear here only).

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <sundials/sundials_context.h>

#include "libopt/mpbvp.h"
#include "libopt/solvers/shooting.h"
#include "libopt/status.h"

namespace libopt::shooting {

struct SegmentRequest {
  int phase = 0;
  double tau_begin = 0.0, tau_end = 1.0;
  const Eigen::VectorXd* y_begin = nullptr;     // not owned
  const Eigen::VectorXd* parameters = nullptr;  // not owned
  bool sensitivities = false;
  // 0: only the end state; n >= 2: also y at n equally spaced τ, ends included.
  int output_points = 0;
};

struct SegmentOutcome {
  Status status = Status::kSolverFailure;
  std::string why;         // empty on success
  double tau_failure = 0;  // where the integration stopped
  Eigen::VectorXd y_end;
  Eigen::MatrixXd d_start;       // ∂y_end/∂y_begin (sensitivities only)
  Eigen::MatrixXd d_parameters;  // ∂y_end/∂P
  Eigen::VectorXd output_tau;
  Eigen::MatrixXd output_y;
  std::int64_t rhs_evaluations = 0;
  std::int64_t steps = 0;
};

// Integrates one segment in fresh CVODES memory on `context` (which must
// not be used by another thread meanwhile). Never throws; never prints.
// A pure function of its inputs: repeated calls give identical bits.
SegmentOutcome integrate(SUNContext context, const Mpbvp& problem, const SegmentRequest& request,
                         const ShootingOptions& options);

}  // namespace libopt::shooting
