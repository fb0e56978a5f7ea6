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
