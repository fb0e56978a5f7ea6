#include "libopt/solvers/condensed_lu.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace libopt {

struct CondensedLu::Impl {
  std::vector<LocalBlock> blocks;
  int n = 0, m = 0;                         // full and condensed sizes
  std::vector<int> col_block, row_block;    // block of an unknown / equation (−1: coupled)
  std::vector<int> reduced_col, reduced_row;  // condensed index of a coupled unknown / equation
  std::vector<int> coupled_col, coupled_row;  // their inverses
  // Per block: the coupled columns its equations touch and the coupled rows
  // its unknowns appear in (condensed indices), and the dense pieces.
  struct Piece {
    std::vector<int> cols, rows;
    Eigen::MatrixXd A_ll, A_lg, A_gl, X;    // X = A_ll⁻¹ A_lg
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  std::vector<Piece> pieces;
  Eigen::SparseMatrix<double> S;
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> s_outer, s_inner;
  SparseLu sparse;
  explicit Impl(SparseLuBackend backend) : sparse(backend) {}
};

CondensedLu::CondensedLu(std::vector<LocalBlock> blocks, SparseLuBackend backend)
    : impl_(std::make_unique<Impl>(backend)) {
  impl_->blocks = std::move(blocks);
}

CondensedLu::~CondensedLu() = default;

void CondensedLu::analyze(const Eigen::SparseMatrix<double>& a) {
  Impl& d = *impl_;
  d.n = static_cast<int>(a.rows());
  d.col_block.assign(d.n, -1);
  d.row_block.assign(d.n, -1);
  for (int b = 0; b < static_cast<int>(d.blocks.size()); ++b) {
    const LocalBlock& k = d.blocks[b];
    for (int i = 0; i < k.size; ++i) {
      d.col_block[k.first_unknown + i] = b;
      d.row_block[k.first_equation + i] = b;
    }
  }
  // Coupled unknowns and equations, numbered in order (as many of each).
  d.reduced_col.assign(d.n, -1);
  d.reduced_row.assign(d.n, -1);
  d.coupled_col.clear();
  d.coupled_row.clear();
  for (int i = 0; i < d.n; ++i) {
    if (d.col_block[i] < 0) {
      d.reduced_col[i] = static_cast<int>(d.coupled_col.size());
      d.coupled_col.push_back(i);
    }
    if (d.row_block[i] < 0) {
      d.reduced_row[i] = static_cast<int>(d.coupled_row.size());
      d.coupled_row.push_back(i);
    }
  }
  d.m = static_cast<int>(d.coupled_col.size());
  d.pieces.assign(d.blocks.size(), {});
  for (int c = 0; c < d.n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const int rb = d.row_block[r], cb = d.col_block[c];
      if (rb >= 0 && cb < 0) d.pieces[rb].cols.push_back(d.reduced_col[c]);
      if (cb >= 0 && rb < 0) d.pieces[cb].rows.push_back(d.reduced_row[r]);
    }
  for (Impl::Piece& p : d.pieces) {
    for (std::vector<int>* v : {&p.cols, &p.rows}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
  }
  d.s_outer.clear();  // the Schur complement's pattern: analysed again
  d.s_inner.clear();
}

bool CondensedLu::factorize(const Eigen::SparseMatrix<double>& a) {
  Impl& d = *impl_;
  if (static_cast<int>(a.rows()) != d.n) analyze(a);
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    Impl::Piece& p = d.pieces[b];
    const int s = d.blocks[b].size;
    p.A_ll.setZero(s, s);
    p.A_lg.setZero(s, static_cast<Eigen::Index>(p.cols.size()));
    p.A_gl.setZero(static_cast<Eigen::Index>(p.rows.size()), s);
  }
  d.triplets.clear();
  auto position = [](const std::vector<int>& v, int x) {
    return static_cast<Eigen::Index>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
  };
  for (int c = 0; c < d.n; ++c) {
    const int cb = d.col_block[c];
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const int rb = d.row_block[r];
      const double v = it.value();
      if (rb >= 0 && cb >= 0) {
        if (rb != cb) {
          message_ = "an eliminated unknown appears in another block's equations";
          return false;
        }
        d.pieces[rb].A_ll(r - d.blocks[rb].first_equation, c - d.blocks[cb].first_unknown) += v;
      } else if (rb >= 0) {
        Impl::Piece& p = d.pieces[rb];
        p.A_lg(r - d.blocks[rb].first_equation, position(p.cols, d.reduced_col[c])) += v;
      } else if (cb >= 0) {
        Impl::Piece& p = d.pieces[cb];
        p.A_gl(position(p.rows, d.reduced_row[r]), c - d.blocks[cb].first_unknown) += v;
      } else {
        d.triplets.emplace_back(d.reduced_row[r], d.reduced_col[c], v);
      }
    }
  }
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    Impl::Piece& p = d.pieces[b];
    p.lu.compute(p.A_ll);
    // PartialPivLU does not report singularity: check the pivots.
    const Eigen::VectorXd pivots = p.lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > 1e-14 * std::max(1.0, pivots.maxCoeff()))) {
      message_ = "a condensed block is singular to working precision";
      return false;
    }
    p.X = p.lu.solve(p.A_lg);
    const Eigen::MatrixXd update = -p.A_gl * p.X;
    for (Eigen::Index i = 0; i < update.rows(); ++i)
      for (Eigen::Index j = 0; j < update.cols(); ++j)
        d.triplets.emplace_back(p.rows[i], p.cols[j], update(i, j));
  }
  d.S.resize(d.m, d.m);
  d.S.setFromTriplets(d.triplets.begin(), d.triplets.end());
  d.S.makeCompressed();
  const bool same = d.s_outer.size() == static_cast<size_t>(d.m + 1) &&
                    std::equal(d.s_outer.begin(), d.s_outer.end(), d.S.outerIndexPtr()) &&
                    d.s_inner.size() == static_cast<size_t>(d.S.nonZeros()) &&
                    std::equal(d.s_inner.begin(), d.s_inner.end(), d.S.innerIndexPtr());
  if (!same) {
    d.sparse.analyze(d.S);
    d.s_outer.assign(d.S.outerIndexPtr(), d.S.outerIndexPtr() + d.m + 1);
    d.s_inner.assign(d.S.innerIndexPtr(), d.S.innerIndexPtr() + d.S.nonZeros());
  }
  if (!d.sparse.factorize(d.S)) {
    message_ = d.sparse.message();
    return false;
  }
  message_.clear();
  return true;
}

Eigen::VectorXd CondensedLu::solve(const Eigen::VectorXd& rhs) const {
  const Impl& d = *impl_;
  Eigen::VectorXd g(d.m);
  for (int i = 0; i < d.m; ++i) g(i) = rhs(d.coupled_row[i]);
  std::vector<Eigen::VectorXd> y(d.blocks.size());
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const Impl::Piece& p = d.pieces[b];
    y[b] = p.lu.solve(rhs.segment(d.blocks[b].first_equation, d.blocks[b].size));
    const Eigen::VectorXd t = p.A_gl * y[b];
    for (size_t i = 0; i < p.rows.size(); ++i) g(p.rows[i]) -= t(static_cast<Eigen::Index>(i));
  }
  const Eigen::VectorXd xg = d.sparse.solve(g);
  Eigen::VectorXd x(d.n);
  for (int i = 0; i < d.m; ++i) x(d.coupled_col[i]) = xg(i);
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const Impl::Piece& p = d.pieces[b];
    Eigen::VectorXd xc(static_cast<Eigen::Index>(p.cols.size()));
    for (size_t j = 0; j < p.cols.size(); ++j) xc(static_cast<Eigen::Index>(j)) = xg(p.cols[j]);
    x.segment(d.blocks[b].first_unknown, d.blocks[b].size) = y[b] - p.X * xc;
  }
  return x;
}

}  // namespace libopt
