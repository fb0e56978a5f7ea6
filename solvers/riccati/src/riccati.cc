#include "libopt/solvers/riccati.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>

#include "input_checks.h"
#include "slicot.h"

namespace libopt {
namespace {

// What SB02MD's INFO codes mean for a continuous-time problem, in words a
// user can act on.
std::string sb02md_failure(int info) {
  switch (info) {
    case 2: return "SB02MD: the Hamiltonian matrix could not be reduced to real Schur form";
    case 3: return "SB02MD: the real Schur form of the Hamiltonian could not be ordered";
    case 4:
      return "SB02MD: the Hamiltonian matrix has fewer than n stable eigenvalues, i.e. "
             "eigenvalues on the imaginary axis: a mode of A on the imaginary axis is not "
             "seen by Q ((Q, A) not detectable there); add state weight on that mode";
    case 5:
      return "SB02MD: the system U11·X = U21 for the solution is singular to working "
             "precision (no stabilising solution)";
    default: return "SB02MD: argument " + std::to_string(-info) + " rejected";
  }
}

}  // namespace

bool CareOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (!(symmetry_tolerance >= 0)) return fail("symmetry_tolerance must be >= 0");
  if (!(definiteness_tolerance >= 0)) return fail("definiteness_tolerance must be >= 0");
  if (!(stabilisability_tolerance > 0 && stabilisability_tolerance < 1))
    return fail("stabilisability_tolerance must lie in (0, 1)");
  if (!(max_relative_residual > 0)) return fail("max_relative_residual must be > 0");
  return true;
}

std::string CareResult::BriefReport() const {
  std::ostringstream s;
  s << "CARE " << to_string(status) << ": relative residual " << relative_residual;
  if (closed_loop_eigenvalues.size() > 0) {
    double slowest = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < closed_loop_eigenvalues.size(); ++i)
      slowest = std::max(slowest, closed_loop_eigenvalues(i).real());
    s << ", slowest closed-loop pole Re = " << slowest;
  }
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& S) {
  const Eigen::MatrixXd BtS = B.transpose() * S;
  const Eigen::MatrixXd residual =
      A.transpose() * S + S * A - BtS.transpose() * R.llt().solve(BtS) + Q;
  return residual.norm();
}

CareResult solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                      const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                      const CareOptions& options) {
  riccati_detail::check_problem(A, B, Q, R, options);
  CareResult result;
  const std::string defect =
      riccati_detail::stabilisability_defect(A, B, options.stabilisability_tolerance);
  if (!defect.empty()) {
    result.status = Status::kInvalidInput;
    result.message = defect;
    return result;
  }

  const int n = static_cast<int>(A.rows());
  const int n2 = 2 * n;
  const Eigen::LLT<Eigen::MatrixXd> r_factor(0.5 * (R + R.transpose()));
  // G = B R⁻¹ Bᵀ, the form SB02MD takes; symmetrised against round-off.
  Eigen::MatrixXd G = B * r_factor.solve(B.transpose());
  G = 0.5 * (G + G.transpose()).eval();
  Eigen::MatrixXd a = A;                               // SB02MD leaves A unchanged for 'C'
  Eigen::MatrixXd x = 0.5 * (Q + Q.transpose());       // in: Q, out: X
  std::vector<double> wr(n2), wi(n2), s(n2 * n2), u(n2 * n2);
  std::vector<int> iwork(n2), bwork(n2);
  // Workspace query is not offered by SB02MD; 6n is the minimum, more helps DGEES.
  const int ldwork = std::max(1, 6 * n + n2 * 64);
  std::vector<double> dwork(ldwork);
  int info = 0;
  const char* scale = options.scale ? "G" : "N";
  sb02md_("C", "D", "U", scale, "S", &n, a.data(), &n, G.data(), &n, x.data(), &n,
          &result.rcond, wr.data(), wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info != 0) {
    result.status = info == 4 ? Status::kInvalidInput : Status::kSolverFailure;
    result.message = sb02md_failure(info);
    return result;
  }
  // SB02MD fills only the upper triangle meaningfully when UPLO = 'U'; make S whole.
  result.S = x.triangularView<Eigen::Upper>();
  result.S.triangularView<Eigen::StrictlyLower>() = result.S.transpose();
  result.K = r_factor.solve(B.transpose() * result.S);
  result.closed_loop_eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(A - B * result.K, false).eigenvalues();

  result.residual_norm = care_residual(A, B, Q, R, result.S);
  const double scale_norm =
      Q.norm() + 2 * A.norm() * result.S.norm() + result.S.squaredNorm() * G.norm();
  result.relative_residual = scale_norm > 0 ? result.residual_norm / scale_norm : 0;
  if (!std::isfinite(result.residual_norm) || !result.S.allFinite()) {
    result.status = Status::kNanDetected;
    result.message = "the computed solution contains NaN or Inf";
    return result;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(result.closed_loop_eigenvalues(i).real() < 0)) {
      std::ostringstream m;
      m << "closed-loop eigenvalue " << result.closed_loop_eigenvalues(i)
        << " is not in the open left half-plane";
      result.status = Status::kUnverified;
      result.message = m.str();
      return result;
    }
  }
  if (result.relative_residual > options.max_relative_residual) {
    std::ostringstream m;
    m << "relative Riccati residual " << result.relative_residual << " exceeds "
      << options.max_relative_residual;
    result.status = Status::kUnverified;
    result.message = m.str();
    return result;
  }
  result.status = Status::kConverged;
  return result;
}

}  // namespace libopt
