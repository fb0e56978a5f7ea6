#pragma once
// Checks of an LQR problem statement before it reaches SLICOT.

#include <string>

#include <Eigen/Dense>

#include "libopt/solvers/riccati.h"

namespace libopt::riccati_detail {

// Throws std::invalid_argument naming the offending matrix and what to change:
// sizes, finiteness, symmetry of Q and R, Q ⪰ 0, R ≻ 0.
void check_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                   const Eigen::MatrixXd& R, const CareOptions& options);

// PBH test on every eigenvalue of A with Re λ ≥ 0. Returns an empty string if
// (A, B) is stabilisable, else a message naming the first uncontrollable mode.
std::string stabilisability_defect(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   double tolerance);

}  // namespace libopt::riccati_detail
