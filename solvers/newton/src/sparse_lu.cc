#include "libopt/solvers/sparse_lu.h"

#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>

namespace libopt {

struct SparseLu::Impl {
  SparseLuBackend backend;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> umfpack;
  Eigen::KLU<Eigen::SparseMatrix<double>> klu;
  bool analyzed = false;
};

SparseLu::SparseLu(SparseLuBackend backend) : impl_(std::make_unique<Impl>()) {
  impl_->backend = backend;
}

SparseLu::~SparseLu() = default;

void SparseLu::analyze(const Eigen::SparseMatrix<double>& a) {
  if (impl_->backend == SparseLuBackend::kUmfpack) {
    impl_->umfpack.analyzePattern(a);
  } else {
    impl_->klu.analyzePattern(a);
  }
  impl_->analyzed = true;
}

bool SparseLu::factorize(const Eigen::SparseMatrix<double>& a) {
  if (!impl_->analyzed) analyze(a);
  Eigen::ComputationInfo info;
  if (impl_->backend == SparseLuBackend::kUmfpack) {
    impl_->umfpack.factorize(a);
    info = impl_->umfpack.info();
  } else {
    impl_->klu.factorize(a);
    info = impl_->klu.info();
  }
  if (info != Eigen::Success) {
    message_ = info == Eigen::NumericalIssue ? "matrix is singular to working precision"
                                              : "sparse factorisation failed";
    return false;
  }
  message_.clear();
  return true;
}

Eigen::VectorXd SparseLu::solve(const Eigen::VectorXd& b) const {
  if (impl_->backend == SparseLuBackend::kUmfpack) return impl_->umfpack.solve(b);
  return impl_->klu.solve(b);
}

}  // namespace libopt
