#pragma once
// Infinite-horizon continuous-time LQR: minimise J = ∫ (xᵀQx + uᵀRu) dt for
// x' = Ax + Bu. The gain is K = R⁻¹BᵀS, S the stabilising solution of the
// continuous algebraic Riccati equation (CARE)
//     AᵀS + SA − SBR⁻¹BᵀS + Q = 0,
// found by SLICOT's SB02OD: the stable deflating subspace of the extended
// Hamiltonian pencil, from an ordered generalized Schur (QZ) form (van Dooren
// 1981; the Schur-vector family of methods behind MATLAB's lqr/care). Working
// on B and R directly, without forming BR⁻¹Bᵀ, keeps the residual at round-off
// level even when ‖Q‖ and ‖BR⁻¹Bᵀ‖ differ by twelve orders of magnitude.
//
// Misuse (wrong sizes, NaN/Inf, Q or R not symmetric, Q not positive
// semi-definite, R not positive definite) throws std::invalid_argument with
// a message saying what to change. A well-formed problem without a
// stabilising solution — (A, B) not stabilisable, or a mode on the imaginary
// axis that Q does not see — returns status kInvalidInput and says why.

#include <string>

#include <Eigen/Dense>

#include "libopt/status.h"

namespace libopt {

struct CareOptions {
  // Q and R must be symmetric to this relative tolerance (‖X − Xᵀ‖ ≤ tol·‖X‖).
  double symmetry_tolerance = 1e-10;
  // Eigenvalues of Q may be as negative as −tol·‖Q‖ (round-off), R's must
  // exceed tol·‖R‖.
  double definiteness_tolerance = 1e-12;
  // A mode λ (Re λ ≥ 0) of A is taken as uncontrollable when the smallest
  // singular value of [A − λI, B] is below tol·‖[A − λI, B]‖.
  double stabilisability_tolerance = 1e-10;
  // Largest accepted relative Riccati residual (see CareResult); above it
  // the solution is reported as kUnverified.
  double max_relative_residual = 1e-8;
  // True if every option is in range; otherwise fills `why` (if given).
  bool validate(std::string* why = nullptr) const;
};

struct CareResult {
  Status status = Status::kSolverFailure;
  std::string message;
  Eigen::MatrixXd K;                         // m×n optimal gain, u = −Kx
  Eigen::MatrixXd S;                         // n×n stabilising CARE solution
  Eigen::VectorXcd closed_loop_eigenvalues;  // eigenvalues of A − BK
  double residual_norm = 0;      // ‖AᵀS + SA − SBR⁻¹BᵀS + Q‖_F
  double relative_residual = 0;  // residual / (‖Q‖ + 2‖A‖‖S‖ + ‖S‖²‖BR⁻¹Bᵀ‖), Frobenius
  double rcond = 0;              // SLICOT's reciprocal condition estimate of the U11 solve

  bool usable() const { return status == Status::kConverged; }
  // One line: status, residual, slowest closed-loop pole.
  std::string brief_report() const;
};

// Solves the LQR problem (A n×n, B n×m, Q n×n, R m×m). Thread-safe.
CareResult solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                      const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                      const CareOptions& options = CareOptions());

// ‖AᵀS + SA − SBR⁻¹BᵀS + Q‖_F for any candidate S (for tests and checks).
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& S);

}  // namespace libopt
