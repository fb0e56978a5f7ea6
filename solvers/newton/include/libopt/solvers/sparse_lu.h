#pragma once
// Sparse LU factorisation by SuiteSparse behind a small interface, so that
// SuiteSparse's headers stay out of the solvers' public headers.

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace libopt {

enum class SparseLuBackend { kUmfpack, kKlu };

class SparseLu {
 public:
  explicit SparseLu(SparseLuBackend backend = SparseLuBackend::kUmfpack);
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;
  // Symbolic analysis, needed again only when the sparsity pattern changes.
  void analyze(const Eigen::SparseMatrix<double>& a);
  // Numeric factorisation; false (with message()) when singular. KLU
  // refactorises a pattern it has factorised before with the same pivot
  // sequence, and pivots again when that loses accuracy (sparse_lu.cc).
  // A pattern other than the analysed one is analysed first.
  bool factorize(const Eigen::SparseMatrix<double>& a);
  // Solves A x = b with the last factorisation.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  const std::string& message() const { return message_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string message_;
};

}  // namespace libopt
