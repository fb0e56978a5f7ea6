#include "libopt/solvers/riccati.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using Catch::Matchers::StartsWith;
using Eigen::MatrixXd;

namespace {

MatrixXd mat(std::initializer_list<std::initializer_list<double>> rows) {
  MatrixXd M(rows.size(), rows.begin()->size());
  int i = 0;
  for (const auto& row : rows) {
    int j = 0;
    for (double v : row) M(i, j++) = v;
    ++i;
  }
  return M;
}

}  // namespace

TEST_CASE("scalar CARE matches its closed form") {
  // 2as − s²b²/r + q = 0  →  s = r(a + √(a² + b²q/r))/b², closed loop −√(a² + b²q/r).
  const double a = 1.0, b = 2.0, q = 3.0, r = 0.5;
  const double root = std::sqrt(a * a + b * b * q / r);
  const auto result = libopt::solve_care(mat({{a}}), mat({{b}}), mat({{q}}), mat({{r}}));
  REQUIRE(result.status == libopt::Status::kConverged);
  CHECK(result.S(0, 0) == Approx(r * (a + root) / (b * b)).epsilon(1e-13));
  CHECK(result.K(0, 0) == Approx((a + root) / b).epsilon(1e-13));
  CHECK(result.closed_loop_eigenvalues(0).real() == Approx(-root).epsilon(1e-12));
  CHECK(result.closed_loop_eigenvalues(0).imag() == 0.0);
  CHECK(result.relative_residual < 1e-14);
}

TEST_CASE("double integrator CARE matches its closed form") {
  // s2 = √(q1 r), s3 = √(r(q2 + 2 s2)), s1 = s2 s3 / r, K = [s2, s3]/r.
  const double q1 = 4.0, q2 = 0.5, r = 0.25;
  const double s2 = std::sqrt(q1 * r), s3 = std::sqrt(r * (q2 + 2 * s2)), s1 = s2 * s3 / r;
  const auto result = libopt::solve_care(mat({{0, 1}, {0, 0}}), mat({{0}, {1}}),
                                         mat({{q1, 0}, {0, q2}}), mat({{r}}));
  REQUIRE(result.status == libopt::Status::kConverged);
  CHECK(result.S(0, 0) == Approx(s1).epsilon(1e-12));
  CHECK(result.S(0, 1) == Approx(s2).epsilon(1e-12));
  CHECK(result.S(1, 0) == Approx(s2).epsilon(1e-12));
  CHECK(result.S(1, 1) == Approx(s3).epsilon(1e-12));
  CHECK(result.K(0, 0) == Approx(s2 / r).epsilon(1e-12));
  CHECK(result.K(0, 1) == Approx(s3 / r).epsilon(1e-12));
  for (int i = 0; i < 2; ++i) CHECK(result.closed_loop_eigenvalues(i).real() < 0);
}

TEST_CASE("badly scaled MIMO problem has a small Riccati residual") {
  // Hill–Clohessy–Wiltshire in-plane model of a 19.6 t chaser: ‖Q‖ ~ 1e3,
  // ‖BR⁻¹Bᵀ‖ ~ 3e-9 — the scaling that makes the Hamiltonian hard.
  const double w = 1.1185e-3, m = 19600;
  const MatrixXd A = mat({{0, 0, 1, 0}, {0, 0, 0, 1}, {0, 0, 0, 2 * w}, {0, 3 * w * w, -2 * w, 0}});
  const MatrixXd B = mat({{0, 0}, {0, 0}, {1 / m, 0}, {0, 1 / m}});
  const MatrixXd Q = Eigen::Vector4d(2000, 1000, 1, 1).asDiagonal();
  const MatrixXd R = MatrixXd::Identity(2, 2);
  const auto result = libopt::solve_care(A, B, Q, R);
  REQUIRE(result.status == libopt::Status::kConverged);
  INFO("relative residual " << result.relative_residual);
  CHECK(result.relative_residual < 1e-14);
  CHECK(result.residual_norm == Approx(libopt::care_residual(A, B, Q, R, result.S)));
  CHECK((result.S - result.S.transpose()).norm() == 0.0);
  CHECK(Eigen::SelfAdjointEigenSolver<MatrixXd>(result.S).eigenvalues().minCoeff() > 0);
  // The gain reproduces K = R⁻¹BᵀS.
  CHECK((result.K - B.transpose() * result.S).norm() < 1e-12 * result.K.norm());
  CHECK_THAT(result.brief_report(), StartsWith("CARE converged"));
  // Forming G = BR⁻¹Bᵀ explicitly (the Schur method on the Hamiltonian
  // matrix, SLICOT SB02MD) left 4.6e-11 here; the pencil method reaches round-off.
}

TEST_CASE("wrong dimensions are rejected with a message saying what to change") {
  const MatrixXd A = MatrixXd::Zero(2, 2), B = MatrixXd::Ones(2, 1);
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  CHECK_THROWS_WITH(libopt::solve_care(MatrixXd::Zero(2, 3), B, Q, R),
                    "solve_care: A must be square and non-empty, is 2x3");
  CHECK_THROWS_WITH(libopt::solve_care(A, MatrixXd::Ones(3, 1), Q, R),
                    "solve_care: B must have as many rows as A (2) and at least one column, is 3x1");
  CHECK_THROWS_WITH(libopt::solve_care(A, B, MatrixXd::Identity(3, 3), R),
                    "solve_care: Q must be 2x2 like A, is 3x3");
  CHECK_THROWS_WITH(libopt::solve_care(A, B, Q, MatrixXd::Identity(2, 2)),
                    "solve_care: R must be 1x1 (one row per input), is 2x2");
}

TEST_CASE("NaN, asymmetric and indefinite weights are rejected") {
  const MatrixXd A = mat({{0, 1}, {0, 0}}), B = mat({{0}, {1}});
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = mat({{1}});
  MatrixXd A_nan = A;
  A_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(libopt::solve_care(A_nan, B, Q, R), "solve_care: A contains NaN or Inf");
  CHECK_THROWS_WITH(libopt::solve_care(A, B, mat({{1, 0.5}, {0, 1}}), R),
                    "solve_care: Q must be symmetric (‖Q − Qᵀ‖ = 0.707107); pass (Q + Qᵀ)/2");
  CHECK_THROWS_WITH(libopt::solve_care(A, B, mat({{1, 0}, {0, -2}}), R),
                    "solve_care: Q must be positive semi-definite (smallest eigenvalue -2); "
                    "make every state weight ≥ 0");
  CHECK_THROWS_WITH(libopt::solve_care(A, B, Q, mat({{0}})),
                    "solve_care: R must be positive definite (smallest eigenvalue 0); "
                    "give every input a weight > 0");
  libopt::CareOptions bad;
  bad.max_relative_residual = 0;
  CHECK_THROWS_WITH(libopt::solve_care(A, B, Q, R, bad),
                    "solve_care: invalid options: max_relative_residual must be > 0");
}

TEST_CASE("an unstabilisable pair is reported, not solved") {
  // The mode at +1 is not reached by the input.
  const auto result = libopt::solve_care(mat({{1, 0}, {0, -1}}), mat({{0}, {1}}),
                                         MatrixXd::Identity(2, 2), mat({{1}}));
  CHECK(result.status == libopt::Status::kInvalidInput);
  CHECK(result.message ==
        "(A, B) is not stabilisable: the mode of A at λ = 1 + 0i is not reached by any input "
        "(rank [A − λI, B] < 2); add an input that acts on it or stabilise it first");
  CHECK(result.K.size() == 0);
  // No input at all (a rocket with no thrust authority).
  const auto no_authority = libopt::solve_care(mat({{0, 2}, {1, 0}}), mat({{0}, {0}}),
                                               MatrixXd::Identity(2, 2), mat({{1}}));
  CHECK(no_authority.status == libopt::Status::kInvalidInput);
  CHECK_THAT(no_authority.message, StartsWith("(A, B) is not stabilisable"));
}

TEST_CASE("a mode on the imaginary axis that Q does not see is reported") {
  // Undamped oscillator, zero state weight: the Hamiltonian keeps ±i.
  const auto result = libopt::solve_care(mat({{0, 1}, {-1, 0}}), mat({{0}, {1}}),
                                         MatrixXd::Zero(2, 2), mat({{1}}));
  CHECK(result.status == libopt::Status::kInvalidInput);
  CHECK(result.message ==
        "SB02OD: the Hamiltonian pencil has fewer than n stable eigenvalues, i.e. eigenvalues "
        "on the imaginary axis: a mode of A on the imaginary axis is not seen by Q ((Q, A) not "
        "detectable there); add state weight on that mode");
}
