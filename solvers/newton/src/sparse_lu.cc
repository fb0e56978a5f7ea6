#include "libopt/solvers/sparse_lu.h"

#include <algorithm>
#include <vector>

#include <Eigen/UmfPackSupport>
#include <klu.h>

namespace libopt {

namespace {

// KLU through its C API rather than Eigen's wrapper, whose factorize always
// runs klu_factor: after the first factorisation of a pattern, klu_refactor
// reuses its pivot sequence and skips the depth-first searches that find
// each column's fill, the bulk of klu_factor's time on the collocation
// Schur complements (as SUNDIALS' KLU solver does). Stale pivots can be
// poor for new values, so a refactorisation whose reciprocal pivot growth
// falls far below the last pivoted one's, or whose crude condition
// estimate is at rounding level, is redone by klu_factor.
class KluLu {
 public:
  KluLu() { klu_defaults(&common_); }
  ~KluLu() { release(); }
  KluLu(const KluLu&) = delete;
  KluLu& operator=(const KluLu&) = delete;

  void analyze(const Eigen::SparseMatrix<double>& a) {
    release();
    copy_pattern(a);
    symbolic_ = klu_analyze(n_, ap_.data(), ai_.data(), &common_);
  }

  // 1: factorised; 0: singular; −1: another failure.
  int factorize(const Eigen::SparseMatrix<double>& a) {
    if (!symbolic_ || !same_pattern(a)) analyze(a);
    if (!symbolic_) return -1;
    double* ax = const_cast<double*>(a.valuePtr());  // KLU's API is not const; it only reads
    if (numeric_ && klu_refactor(ap_.data(), ai_.data(), ax, symbolic_, numeric_, &common_) &&
        klu_rgrowth(ap_.data(), ai_.data(), ax, symbolic_, numeric_, &common_) &&
        common_.rgrowth >= kGrowthRatio * pivoted_rgrowth_ && klu_rcond(symbolic_, numeric_, &common_) &&
        common_.rcond > kMinRcond)
      return 1;
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(ap_.data(), ai_.data(), ax, symbolic_, &common_);
    if (!numeric_) return common_.status == KLU_SINGULAR ? 0 : -1;
    pivoted_rgrowth_ =
        klu_rgrowth(ap_.data(), ai_.data(), ax, symbolic_, numeric_, &common_) ? common_.rgrowth : 0.0;
    return 1;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    Eigen::VectorXd x = b;
    if (numeric_) klu_solve(symbolic_, numeric_, n_, 1, x.data(), &common_);
    return x;
  }

 private:
  // A refactorisation may lose at most this factor of the pivoted one's
  // reciprocal pivot growth, and must keep a crude reciprocal condition
  // estimate above rounding.
  static constexpr double kGrowthRatio = 1e-3;
  static constexpr double kMinRcond = 1e-14;

  void copy_pattern(const Eigen::SparseMatrix<double>& a) {
    n_ = static_cast<int>(a.cols());
    ap_.assign(a.outerIndexPtr(), a.outerIndexPtr() + n_ + 1);
    ai_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  }
  bool same_pattern(const Eigen::SparseMatrix<double>& a) const {
    return a.cols() == n_ && a.nonZeros() == static_cast<Eigen::Index>(ai_.size()) &&
           std::equal(ap_.begin(), ap_.end(), a.outerIndexPtr()) &&
           std::equal(ai_.begin(), ai_.end(), a.innerIndexPtr());
  }
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }

  mutable klu_common common_;  // KLU's statistics, written by every call
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  double pivoted_rgrowth_ = 0.0;
  int n_ = 0;
  std::vector<int> ap_, ai_;
};

}  // namespace

struct SparseLu::Impl {
  SparseLuBackend backend;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> umfpack;
  KluLu klu;
  bool analyzed = false;
};

SparseLu::SparseLu(SparseLuBackend backend) : impl_(std::make_unique<Impl>()) {
  impl_->backend = backend;
}

SparseLu::~SparseLu() = default;

void SparseLu::analyze(const Eigen::SparseMatrix<double>& a) {
  if (!a.isCompressed()) {
    Eigen::SparseMatrix<double> c = a;
    c.makeCompressed();
    return analyze(c);
  }
  if (impl_->backend == SparseLuBackend::kUmfpack) {
    impl_->umfpack.analyzePattern(a);
  } else {
    impl_->klu.analyze(a);
  }
  impl_->analyzed = true;
}

bool SparseLu::factorize(const Eigen::SparseMatrix<double>& a) {
  if (!a.isCompressed()) {
    Eigen::SparseMatrix<double> c = a;
    c.makeCompressed();
    return factorize(c);
  }
  if (!impl_->analyzed) analyze(a);
  Eigen::ComputationInfo info;
  if (impl_->backend == SparseLuBackend::kUmfpack) {
    impl_->umfpack.factorize(a);
    info = impl_->umfpack.info();
  } else {
    const int k = impl_->klu.factorize(a);
    info = k == 1 ? Eigen::Success : k == 0 ? Eigen::NumericalIssue : Eigen::InvalidInput;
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
