#include "input_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace libopt::riccati_detail {
namespace {

std::string shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("solve_care: " + message);
}

void check_symmetric(const Eigen::MatrixXd& M, const char* name, double tolerance) {
  const double asymmetry = (M - M.transpose()).norm();
  std::ostringstream s;
  s << name << " must be symmetric (‖" << name << " − " << name << "ᵀ‖ = " << asymmetry
    << "); pass (" << name << " + " << name << "ᵀ)/2";
  require(asymmetry <= tolerance * M.norm(), s.str());
}

}  // namespace

void check_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                   const Eigen::MatrixXd& R, const CareOptions& options) {
  std::string why;
  const bool options_valid = options.validate(&why);  // fills `why` before it is used
  require(options_valid, "invalid options: " + why);
  const Eigen::Index n = A.rows();
  require(n > 0 && A.cols() == n, "A must be square and non-empty, is " + shape(A));
  require(B.rows() == n && B.cols() > 0,
          "B must have as many rows as A (" + std::to_string(n) + ") and at least one column, is " +
              shape(B));
  const Eigen::Index m = B.cols();
  require(Q.rows() == n && Q.cols() == n,
          "Q must be " + std::to_string(n) + "x" + std::to_string(n) + " like A, is " + shape(Q));
  require(R.rows() == m && R.cols() == m,
          "R must be " + std::to_string(m) + "x" + std::to_string(m) + " (one row per input), is " +
              shape(R));
  require(A.allFinite(), "A contains NaN or Inf");
  require(B.allFinite(), "B contains NaN or Inf");
  require(Q.allFinite(), "Q contains NaN or Inf");
  require(R.allFinite(), "R contains NaN or Inf");
  check_symmetric(Q, "Q", options.symmetry_tolerance);
  check_symmetric(R, "R", options.symmetry_tolerance);

  const Eigen::MatrixXd Qs = 0.5 * (Q + Q.transpose());
  const Eigen::MatrixXd Rs = 0.5 * (R + R.transpose());
  const double q_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Qs).eigenvalues().minCoeff();
  const double r_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Rs).eigenvalues().minCoeff();
  {
    std::ostringstream s;
    s << "Q must be positive semi-definite (smallest eigenvalue " << q_min
      << "); make every state weight ≥ 0";
    require(q_min >= -options.definiteness_tolerance * Qs.norm(), s.str());
  }
  {
    std::ostringstream s;
    s << "R must be positive definite (smallest eigenvalue " << r_min
      << "); give every input a weight > 0";
    require(r_min > options.definiteness_tolerance * Rs.norm(), s.str());
  }
}

std::string stabilisability_defect(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   double tolerance) {
  const Eigen::Index n = A.rows();
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = eigenvalues(i);
    // Only modes that are not already decaying need the input.
    if (lambda.real() < -tolerance * std::max(1.0, A.norm())) continue;
    Eigen::MatrixXcd pbh(n, n + B.cols());
    pbh.leftCols(n) = A.cast<std::complex<double>>() -
                      lambda * Eigen::MatrixXcd::Identity(n, n);
    pbh.rightCols(B.cols()) = B.cast<std::complex<double>>();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(pbh).singularValues();
    if (sv(n - 1) <= tolerance * sv(0)) {
      std::ostringstream s;
      s << "(A, B) is not stabilisable: the mode of A at λ = " << lambda.real()
        << (lambda.imag() < 0 ? " − " : " + ") << std::abs(lambda.imag())
        << "i is not reached by any input (rank [A − λI, B] < " << n
        << "); add an input that acts on it or stabilise it first";
      return s.str();
    }
  }
  return "";
}

}  // namespace libopt::riccati_detail
