#include "libopt/solvers/condensed_lu.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/LU>

namespace libopt {

struct CondensedLu::Impl {
  std::vector<LocalBlock> blocks;
  int n = 0, m = 0;                           // full and condensed sizes
  std::vector<int> col_block, row_block;      // block of an unknown / equation (−1: coupled)
  std::vector<int> reduced_col, reduced_row;  // condensed index of a coupled unknown / equation
  std::vector<int> coupled_col, coupled_row;  // their inverses
  // Where each stored entry of A goes (in A's compressed order, fixed by
  // analyze): kind 0 into S's values, 1 into its block's A_ll, 2 into A_lg,
  // 3 into A_gl; dest the index inside that array.
  std::vector<unsigned char> kind;
  std::vector<int> dest;
  // Per block: the coupled columns its equations touch and the coupled rows
  // its unknowns appear in (condensed indices), the dense pieces, and where
  // −A_gl A_ll⁻¹ A_lg lands in S's values.
  struct Piece {
    std::vector<int> cols, rows, slots;
    // The update −A_gl A_ll⁻¹ A_lg through whichever side has fewer
    // right-hand sides: X = A_ll⁻¹ A_lg (one per coupled column) or, when
    // the block touches fewer coupled rows than columns (a collocation
    // interval: one node's equations, both nodes' unknowns), W = A_gl A_ll⁻¹
    // by the transposed solve, half the triangular solves there.
    Eigen::MatrixXd A_ll, A_lg, A_gl, X, W, Wt, update;
    bool by_rows = false;  // W, not X
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  std::vector<Piece> pieces;
  Eigen::SparseMatrix<double> S;  // pattern fixed by analyze, values refilled
  int nnz = -1;                   // A's stored entries at analyze
  bool valid = false;             // analyze succeeded (else message_ says why)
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
  d.valid = false;
  d.n = static_cast<int>(a.rows());
  d.nnz = static_cast<int>(a.nonZeros());
  if (a.cols() != a.rows()) {
    message_ = "the matrix is not square";
    return;
  }
  d.col_block.assign(d.n, -1);
  d.row_block.assign(d.n, -1);
  for (int b = 0; b < static_cast<int>(d.blocks.size()); ++b) {
    const LocalBlock& k = d.blocks[b];
    const bool inside = k.size > 0 && k.first_unknown >= 0 && k.first_equation >= 0 &&
                        k.first_unknown <= d.n - k.size && k.first_equation <= d.n - k.size;
    if (!inside) {
      message_ = "local block " + std::to_string(b) + " lies outside the " + std::to_string(d.n) + " unknowns";
      return;
    }
    for (int i = 0; i < k.size; ++i) {
      if (d.col_block[k.first_unknown + i] >= 0 || d.row_block[k.first_equation + i] >= 0) {
        message_ = "local blocks " + std::to_string(d.col_block[k.first_unknown + i] >= 0
                                                         ? d.col_block[k.first_unknown + i]
                                                         : d.row_block[k.first_equation + i]) +
                   " and " + std::to_string(b) + " overlap";
        return;
      }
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
  d.kind.assign(d.nnz, 0);
  d.dest.assign(d.nnz, -1);
  // First pass, in A's column order: each block's coupled columns (they
  // come in increasing order: no sort, no search) and its coupled rows;
  // the destinations inside a block (A_ll) and in A_lg, which only need
  // the column's place in the block's list, its last entry.
  std::vector<int> last_column(d.blocks.size(), -1), row_mark(d.n, -1);
  for (int c = 0; c < d.n; ++c) {
    const int cb = d.col_block[c];
    for (int e = a.outerIndexPtr()[c]; e < a.outerIndexPtr()[c + 1]; ++e) {
      const int r = a.innerIndexPtr()[e];
      const int rb = d.row_block[r];
      if (rb >= 0 && cb >= 0) {
        if (rb != cb) continue;  // kind stays 0 with dest −1: reported by factorize
        const int s = d.blocks[rb].size;
        d.kind[e] = 1;
        d.dest[e] = (r - d.blocks[rb].first_equation) + s * (c - d.blocks[cb].first_unknown);
      } else if (rb >= 0) {
        std::vector<int>& cols = d.pieces[rb].cols;
        if (last_column[rb] != c) {
          last_column[rb] = c;
          cols.push_back(d.reduced_col[c]);
        }
        d.kind[e] = 2;
        d.dest[e] = (r - d.blocks[rb].first_equation) + d.blocks[rb].size * static_cast<int>(cols.size() - 1);
      } else if (cb >= 0 && row_mark[r] != cb) {
        // A block's columns are consecutive: the mark drops repeats (rows
        // come unsorted from several columns: sorted below).
        row_mark[r] = cb;
        d.pieces[cb].rows.push_back(d.reduced_row[r]);
      }
    }
  }
  for (Impl::Piece& p : d.pieces)
    if (!std::is_sorted(p.rows.begin(), p.rows.end())) std::sort(p.rows.begin(), p.rows.end());
  // S's pattern, column by column: the coupled rows of A's column and the
  // rows of every block whose equations touch that column (a marker drops
  // repeats; each column is then sorted). Counting, not a sort of all
  // (column, row) pairs: on fine meshes those are 10⁵ and more.
  std::vector<int> touch_outer(d.m + 1, 0);
  for (const Impl::Piece& p : d.pieces)
    for (int c : p.cols) ++touch_outer[c + 1];
  for (int c = 0; c < d.m; ++c) touch_outer[c + 1] += touch_outer[c];
  std::vector<int> touch(touch_outer[d.m]), fill(touch_outer.begin(), touch_outer.end() - 1);
  for (int b = 0; b < static_cast<int>(d.pieces.size()); ++b)
    for (int c : d.pieces[b].cols) touch[fill[c]++] = b;
  std::vector<int> outer(d.m + 1, 0), inner, mark(d.m, -1);
  inner.reserve(static_cast<size_t>(d.nnz));
  for (int cc = 0; cc < d.m; ++cc) {
    const size_t start = inner.size();
    auto keep = [&](int r) {
      if (mark[r] == cc) return;
      mark[r] = cc;
      inner.push_back(r);
    };
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, d.coupled_col[cc]); it; ++it)
      if (d.row_block[it.row()] < 0) keep(d.reduced_row[it.row()]);
    for (int t = touch_outer[cc]; t < touch_outer[cc + 1]; ++t)
      for (int r : d.pieces[touch[t]].rows) keep(r);
    std::sort(inner.begin() + static_cast<std::ptrdiff_t>(start), inner.end());
    outer[cc + 1] = static_cast<int>(inner.size());
  }
  d.S.resize(d.m, d.m);
  d.S.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), d.S.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), d.S.innerIndexPtr());
  std::fill(d.S.valuePtr(), d.S.valuePtr() + inner.size(), 0.0);
  // Second pass: the destinations in S (a coupled column's rows scattered
  // to their value index first) and in A_gl (the block's rows scattered to
  // their place in its list, once per block).
  std::vector<int> where(d.m, -1);
  int scattered_block = -1;
  for (int c = 0; c < d.n; ++c) {
    const int cb = d.col_block[c];
    if (cb < 0) {
      const int cc = d.reduced_col[c];
      for (int e = outer[cc]; e < outer[cc + 1]; ++e) where[inner[e]] = e;
    } else if (cb != scattered_block) {
      scattered_block = cb;
      const std::vector<int>& rows = d.pieces[cb].rows;
      for (size_t i = 0; i < rows.size(); ++i) where[rows[i]] = static_cast<int>(i);
    }
    for (int e = a.outerIndexPtr()[c]; e < a.outerIndexPtr()[c + 1]; ++e) {
      const int r = a.innerIndexPtr()[e];
      if (d.row_block[r] >= 0) continue;  // kinds 1 and 2, done
      if (cb >= 0) {
        const int rows = static_cast<int>(d.pieces[cb].rows.size());
        d.kind[e] = 3;
        d.dest[e] = where[d.reduced_row[r]] + rows * (c - d.blocks[cb].first_unknown);
      } else {
        d.dest[e] = where[d.reduced_row[r]];
      }
    }
    if (cb < 0) scattered_block = -1;  // `where` now holds S's positions
  }
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    Impl::Piece& p = d.pieces[b];
    const int s = d.blocks[b].size;
    p.slots.clear();
    for (int c : p.cols) {  // column-major, as update; p.rows sorted, so is S's column
      const int* at = inner.data() + outer[c];
      for (int r : p.rows) {
        while (*at < r) ++at;
        p.slots.push_back(static_cast<int>(at - inner.data()));
      }
    }
    p.A_ll.setZero(s, s);
    p.A_lg.setZero(s, static_cast<Eigen::Index>(p.cols.size()));
    p.A_gl.setZero(static_cast<Eigen::Index>(p.rows.size()), s);
  }
  d.sparse.analyze(d.S);
  d.valid = true;
  message_.clear();
}

bool CondensedLu::factorize(const Eigen::SparseMatrix<double>& a) {
  Impl& d = *impl_;
  if (static_cast<int>(a.rows()) != d.n || static_cast<int>(a.nonZeros()) != d.nnz) analyze(a);
  if (!d.valid) return false;  // message_ says why
  for (Impl::Piece& p : d.pieces) {
    p.A_ll.setZero();
    p.A_lg.setZero();
    p.A_gl.setZero();
  }
  double* S = d.S.valuePtr();
  std::fill(S, S + d.S.nonZeros(), 0.0);
  const double* v = a.valuePtr();
  for (int c = 0; c < d.n; ++c) {
    const int cb = d.col_block[c];
    for (int e = a.outerIndexPtr()[c]; e < a.outerIndexPtr()[c + 1]; ++e) {
      const int at = d.dest[e];
      switch (d.kind[e]) {
        case 0:
          if (at < 0) {
            message_ = "an eliminated unknown appears in another block's equations";
            return false;
          }
          S[at] += v[e];
          break;
        case 1: d.pieces[cb].A_ll.data()[at] += v[e]; break;
        case 2: d.pieces[d.row_block[a.innerIndexPtr()[e]]].A_lg.data()[at] += v[e]; break;
        default: d.pieces[cb].A_gl.data()[at] += v[e]; break;
      }
    }
  }
  for (Impl::Piece& p : d.pieces) {
    p.lu.compute(p.A_ll);
    // PartialPivLU does not report singularity: check the pivots.
    const auto pivots = p.lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > 1e-14 * std::max(1.0, pivots.maxCoeff()))) {
      message_ = "a condensed block is singular to working precision";
      return false;
    }
    p.by_rows = p.A_gl.rows() < p.A_lg.cols();
    if (p.by_rows) {
      p.Wt = p.lu.transpose().solve(p.A_gl.transpose());  // A_ll⁻ᵀ A_glᵀ
      p.W = p.Wt.transpose();
      p.update.noalias() = p.W * p.A_lg;
    } else {
      p.X = p.lu.solve(p.A_lg);
      p.update.noalias() = p.A_gl * p.X;
    }
    for (Eigen::Index i = 0; i < p.update.size(); ++i) S[p.slots[i]] -= p.update.data()[i];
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
  // y = A_ll⁻¹ b_l (kept for the back substitution through X), and
  // g = b_g − A_gl A_ll⁻¹ b_l.
  std::vector<Eigen::VectorXd> y(d.blocks.size());
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const Impl::Piece& p = d.pieces[b];
    const auto local = rhs.segment(d.blocks[b].first_equation, d.blocks[b].size);
    Eigen::VectorXd t;
    if (p.by_rows) {
      t.noalias() = p.W * local;
    } else {
      y[b] = p.lu.solve(local);
      t.noalias() = p.A_gl * y[b];
    }
    for (size_t i = 0; i < p.rows.size(); ++i) g(p.rows[i]) -= t(static_cast<Eigen::Index>(i));
  }
  const Eigen::VectorXd xg = d.sparse.solve(g);
  Eigen::VectorXd x(d.n);
  for (int i = 0; i < d.m; ++i) x(d.coupled_col[i]) = xg(i);
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const Impl::Piece& p = d.pieces[b];
    Eigen::VectorXd xc(static_cast<Eigen::Index>(p.cols.size()));
    for (size_t j = 0; j < p.cols.size(); ++j) xc(static_cast<Eigen::Index>(j)) = xg(p.cols[j]);
    // x_l = A_ll⁻¹ (b_l − A_lg x_g)
    if (p.by_rows)
      x.segment(d.blocks[b].first_unknown, d.blocks[b].size) =
          p.lu.solve(rhs.segment(d.blocks[b].first_equation, d.blocks[b].size) - p.A_lg * xc);
    else
      x.segment(d.blocks[b].first_unknown, d.blocks[b].size) = y[b] - p.X * xc;
  }
  return x;
}

}  // namespace libopt
