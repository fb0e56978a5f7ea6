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

// What SB02OD's INFO codes mean for a continuous-time problem, in words a
// user can act on.
std::string sb02od_failure(int info) {
  switch (info) {
    case 1: return "SB02OD: the extended Hamiltonian pencil is singular (check R)";
    case 2: return "SB02OD: the QZ algorithm failed";
    case 3: return "SB02OD: the generalized eigenvalues could not be reordered";
    case 4:
      return "SB02OD: after reordering, round-off moved eigenvalues across the imaginary axis";
    case 5:
      return "SB02OD: the Hamiltonian pencil has fewer than n stable eigenvalues, i.e. "
             "eigenvalues on the imaginary axis: a mode of A on the imaginary axis is not "
             "seen by Q ((Q, A) not detectable there); add state weight on that mode";
    case 6:
      return "SB02OD: the system U11·X = U21 for the solution is singular (no stabilising "
             "solution)";
    default: return "SB02OD: argument " + std::to_string(-info) + " rejected";
  }
}

}  // namespace

bool CareOptions::validate(std::string* why) const {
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

std::string CareResult::brief_report() const {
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
  const int m = static_cast<int>(B.cols());
  const int n2 = 2 * n, n2m = 2 * n + m;
  const int p = 1;     // only used with factored weights
  const int ldl = 1;   // L = 0 (no cross term)
  const double tol = 0;  // SLICOT's default: machine precision
  Eigen::MatrixXd a = A, b = B;
  Eigen::MatrixXd q = 0.5 * (Q + Q.transpose());
  Eigen::MatrixXd r = 0.5 * (R + R.transpose());
  Eigen::MatrixXd x(n, n);
  double l = 0;
  std::vector<double> alfar(n2), alfai(n2), beta(n2), s(n2m * n2m), t(n2m * n2), u(n2 * n2);
  std::vector<int> iwork(std::max({1, m, n2})), bwork(n2);
  // SB02OD offers no workspace query; the documented minimum plus room for DGGES.
  const int ldwork = std::max({7 * (n2 + 1) + 16, 16 * n, n2m, 3 * m}) + 64 * n2m;
  std::vector<double> dwork(ldwork);
  int info = 0;
  sb02od_("C", "B", "N", "U", "Z", "S", &n, &m, &p, a.data(), &n, b.data(), &n, q.data(), &n,
          r.data(), &m, &l, &ldl, &result.rcond, x.data(), &n, alfar.data(), alfai.data(),
          beta.data(), s.data(), &n2m, t.data(), &n2m, u.data(), &n2, &tol, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0) {
    result.status = info == 5 ? Status::kInvalidInput : Status::kSolverFailure;
    result.message = sb02od_failure(info);
    return result;
  }
  const Eigen::LLT<Eigen::MatrixXd> r_factor(r);
  result.S = 0.5 * (x + x.transpose());  // symmetric up to round-off; make it exact
  result.K = r_factor.solve(B.transpose() * result.S);
  result.closed_loop_eigenvalues =
      Eigen::EigenSolver<Eigen::MatrixXd>(A - B * result.K, false).eigenvalues();

  result.residual_norm = care_residual(A, B, Q, R, result.S);
  const Eigen::MatrixXd G = B * r_factor.solve(B.transpose());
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
      std::ostringstream why;
      why << "closed-loop eigenvalue " << result.closed_loop_eigenvalues(i)
        << " is not in the open left half-plane";
      result.status = Status::kUnverified;
      result.message = why.str();
      return result;
    }
  }
  if (result.relative_residual > options.max_relative_residual) {
    std::ostringstream why;
    why << "relative Riccati residual " << result.relative_residual << " exceeds "
        << options.max_relative_residual;
    result.status = Status::kUnverified;
    result.message = why.str();
    return result;
  }
  result.status = Status::kConverged;
  return result;
}

}  // namespace libopt
