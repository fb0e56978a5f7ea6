// Both sparse LU back-ends solve, and report a singular matrix instead of
// returning garbage.
#include <catch2/catch.hpp>

#include <Eigen/SparseCore>

#include "libopt/solvers/sparse_lu.h"

using namespace libopt;

namespace {

Eigen::SparseMatrix<double> tridiagonal(int n, double diagonal) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diagonal);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

}  // namespace

TEST_CASE("sparse LU: UMFPACK and KLU solve the same system") {
  const Eigen::SparseMatrix<double> a = tridiagonal(50, 4.0);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(50, -1.0, 2.0);
  for (SparseLuBackend backend : {SparseLuBackend::kUmfpack, SparseLuBackend::kKlu}) {
    SparseLu lu(backend);
    REQUIRE(lu.factorize(a));
    const Eigen::VectorXd x = lu.solve(b);
    CHECK((a * x - b).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("sparse LU: a singular matrix is reported by both back-ends") {
  Eigen::SparseMatrix<double> a = tridiagonal(6, 2.0);
  // Row 3 := row 2 (structurally non-singular, numerically singular).
  Eigen::MatrixXd d = Eigen::MatrixXd(a);
  d.row(3) = d.row(2);
  a = d.sparseView();
  a.makeCompressed();
  for (SparseLuBackend backend : {SparseLuBackend::kUmfpack, SparseLuBackend::kKlu}) {
    SparseLu lu(backend);
    CHECK_FALSE(lu.factorize(a));
    CHECK_FALSE(lu.message().empty());
  }
}

namespace {

// 2×2 blocks [p 1; 1 2] down the diagonal, each coupled to the next by a
// small entry, so that the whole matrix is one irreducible block for KLU.
Eigen::SparseMatrix<double> pivot_blocks(int blocks, double p) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < blocks; ++k) {
    const int i = 2 * k;
    t.emplace_back(i, i, p);
    t.emplace_back(i, i + 1, 1.0);
    t.emplace_back(i + 1, i, 1.0);
    t.emplace_back(i + 1, i + 1, 2.0);
    t.emplace_back(i + 1, (i + 2) % (2 * blocks), 1e-3);
  }
  Eigen::SparseMatrix<double> a(2 * blocks, 2 * blocks);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

double relative_residual(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& b) {
  return (a * x - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

// KLU refactorises a pattern it has factorised with the old pivot sequence;
// when the new values make those pivots poor, it must pivot again.
TEST_CASE("sparse LU: KLU's refactorisation stays accurate when the pivots go stale") {
  const Eigen::SparseMatrix<double> first = pivot_blocks(20, 4.0);  // diagonal pivots
  const Eigen::SparseMatrix<double> close = pivot_blocks(20, 3.0);  // still good pivots
  const Eigen::SparseMatrix<double> stale = pivot_blocks(20, 1e-13);  // would need row swaps
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(40, -1.0, 2.0);
  SparseLu lu(SparseLuBackend::kKlu);
  lu.analyze(first);
  for (const Eigen::SparseMatrix<double>* a : {&first, &close, &stale, &first, &stale}) {
    REQUIRE(lu.factorize(*a));
    CHECK(relative_residual(*a, lu.solve(b), b) < 1e-14);
  }
}

TEST_CASE("sparse LU: KLU reports a matrix that became singular after a good factorisation") {
  Eigen::SparseMatrix<double> a = tridiagonal(6, 2.0);
  SparseLu lu(SparseLuBackend::kKlu);
  REQUIRE(lu.factorize(a));
  // The same pattern, rows 2 and 3 equal on it.
  Eigen::SparseMatrix<double> singular = a;
  singular.coeffRef(2, 1) = 0.0;
  singular.coeffRef(2, 2) = 1.0;
  singular.coeffRef(2, 3) = 1.0;
  singular.coeffRef(3, 2) = 1.0;
  singular.coeffRef(3, 3) = 1.0;
  singular.coeffRef(3, 4) = 0.0;
  singular.coeffRef(4, 3) = 1.0;
  REQUIRE(singular.nonZeros() == a.nonZeros());
  CHECK_FALSE(lu.factorize(singular));
  CHECK_FALSE(lu.message().empty());
  // And recovers on a regular one.
  REQUIRE(lu.factorize(a));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(6);
  CHECK(relative_residual(a, lu.solve(b), b) < 1e-14);
}

TEST_CASE("sparse LU: a new pattern without analyze, and an uncompressed matrix") {
  SparseLu lu(SparseLuBackend::kKlu);
  REQUIRE(lu.factorize(tridiagonal(10, 4.0)));
  Eigen::SparseMatrix<double> b = tridiagonal(12, 3.0);
  b.uncompress();
  REQUIRE(lu.factorize(b));
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(12);
  CHECK(relative_residual(b, lu.solve(rhs), rhs) < 1e-14);
}
