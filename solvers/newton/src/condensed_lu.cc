#include "libopt/solvers/condensed_lu.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "libopt/solvers/task_pool.h"

namespace libopt {

struct CondensedLu::Impl {
  std::vector<LocalBlock> blocks;
  int n = 0, m = 0;                           // full and condensed sizes
  std::vector<int> col_block, row_block;      // block of an unknown / equation (−1: coupled)
  std::vector<int> reduced_col, reduced_row;  // condensed index of a coupled unknown / equation
  std::vector<int> coupled_col, coupled_row;  // their inverses
  // Per block: the coupled columns its equations touch and the coupled rows
  // its unknowns appear in (condensed indices, sorted), the dense pieces,
  // and where −A_gl A_ll⁻¹ A_lg lands in S's values.
  struct Piece {
    std::vector<int> cols, rows, slots;
    std::vector<int> matrix_blocks;  // the matrix blocks copied into A_ll, A_lg, A_gl
    // The update −A_gl A_ll⁻¹ A_lg through whichever side has fewer
    // right-hand sides: X = A_ll⁻¹ A_lg (one per coupled column) or, when
    // the block touches fewer coupled rows than columns (a collocation
    // interval: one node's equations, both nodes' unknowns), W = A_gl A_ll⁻¹
    // by the transposed solve, half the triangular solves there.
    Eigen::MatrixXd A_ll, A_lg, A_gl, X, W, Wt, update;
    bool by_rows = false;  // W, not X
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
    mutable Eigen::VectorXd y, t, x_g;  // a solve's scratch (solve is not re-entrant)
  };
  std::vector<Piece> pieces;
  // Where a matrix block goes: S, its local block's A_ll, A_lg (local rows,
  // coupled columns) or A_gl (coupled rows, local columns); per column of
  // it, the offset of its first row in that array (its rows are
  // consecutive there too: one contiguous copy per column).
  enum Target : unsigned char { kNone, kS, kLocal, kLocalCoupled, kCoupledLocal };
  struct Destination {
    Target target = kNone;
    int piece = -1;
    int first = 0;  // into column_offset
  };
  std::vector<Destination> destination;  // per matrix block
  std::vector<int> coupled_blocks;       // the matrix blocks copied into S
  std::vector<int> column_offset;        // per matrix block column
  std::vector<BlockSparseMatrix::Block> analysed;  // the structure analysed
  Eigen::SparseMatrix<double> S;  // pattern fixed by analyze, values refilled
  bool valid = false;             // analyze succeeded (else message_ says why)
  SparseLu sparse;
  explicit Impl(SparseLuBackend backend) : sparse(backend) {}
};

CondensedLu::CondensedLu(std::vector<LocalBlock> blocks, SparseLuBackend backend)
    : impl_(std::make_unique<Impl>(backend)) {
  impl_->blocks = std::move(blocks);
}

CondensedLu::~CondensedLu() = default;

namespace {

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

int position(const std::vector<int>& sorted, int value) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin());
}

}  // namespace

void CondensedLu::analyze(const BlockSparseMatrix& a, TaskPool* pool) {
  Impl& d = *impl_;
  d.valid = false;
  d.n = a.size();
  d.analysed = a.blocks();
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
  // Each matrix block lies in one local block's equations or in coupled
  // ones, and in one local block's unknowns or in coupled ones.
  const std::vector<BlockSparseMatrix::Block>& mb = a.blocks();
  d.destination.assign(mb.size(), {});
  auto uniform = [](const std::vector<int>& owner, int first, int count) {
    for (int i = 1; i < count; ++i)
      if (owner[first + i] != owner[first]) return false;
    return true;
  };
  for (size_t k = 0; k < mb.size(); ++k) {
    const BlockSparseMatrix::Block& b = mb[k];
    if (b.rows == 0 || b.cols == 0) continue;
    auto name = [k] { return "matrix block " + std::to_string(k); };
    if (b.rows < 0 || b.cols < 0 || b.row < 0 || b.col < 0 || b.row > d.n - b.rows || b.col > d.n - b.cols) {
      message_ = name() + " lies outside the " + std::to_string(d.n) + " unknowns";
      return;
    }
    if (!uniform(d.row_block, b.row, b.rows) || !uniform(d.col_block, b.col, b.cols)) {
      message_ = name() + " straddles the edge of a local block (split it there)";
      return;
    }
    const int rb = d.row_block[b.row], cb = d.col_block[b.col];
    if (rb >= 0 && cb >= 0 && rb != cb) {
      message_ = "an eliminated unknown appears in another block's equations (" + name() + ")";
      return;
    }
    if (rb >= 0 && cb < 0)
      for (int j = 0; j < b.cols; ++j) d.pieces[rb].cols.push_back(d.reduced_col[b.col + j]);
    if (rb < 0 && cb >= 0)
      for (int i = 0; i < b.rows; ++i) d.pieces[cb].rows.push_back(d.reduced_row[b.row + i]);
  }
  for (Impl::Piece& p : d.pieces) {
    sort_unique(p.cols);
    sort_unique(p.rows);
  }
  // S's pattern, column by column: the rows of the coupled blocks in that
  // column and of every local block whose equations touch it (its Schur
  // update), as ranges of consecutive rows (a block's rows, a piece's runs),
  // gathered by counting, sorted per column (a handful) and merged.
  using Range = std::pair<int, int>;  // [first, last) condensed rows
  std::vector<std::vector<Range>> runs(d.pieces.size());
  for (size_t b = 0; b < d.pieces.size(); ++b)
    for (int r : d.pieces[b].rows) {
      if (runs[b].empty() || runs[b].back().second != r) runs[b].push_back({r, r});
      ++runs[b].back().second;
    }
  auto coupled_block = [&](const BlockSparseMatrix::Block& b) {
    return b.rows > 0 && b.cols > 0 && d.row_block[b.row] < 0 && d.col_block[b.col] < 0;
  };
  std::vector<int> count(d.m + 1, 0);
  for (const BlockSparseMatrix::Block& b : mb)
    if (coupled_block(b))
      for (int j = 0; j < b.cols; ++j) ++count[d.reduced_col[b.col + j] + 1];
  for (size_t b = 0; b < d.pieces.size(); ++b)
    for (int c : d.pieces[b].cols) count[c + 1] += static_cast<int>(runs[b].size());
  for (int c = 0; c < d.m; ++c) count[c + 1] += count[c];
  std::vector<Range> ranges(count[d.m]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (const BlockSparseMatrix::Block& b : mb)
    if (coupled_block(b))
      for (int j = 0; j < b.cols; ++j) {
        const int r0 = d.reduced_row[b.row];
        ranges[fill[d.reduced_col[b.col + j]]++] = {r0, r0 + b.rows};
      }
  for (size_t b = 0; b < d.pieces.size(); ++b)
    for (int c : d.pieces[b].cols)
      for (const Range& r : runs[b]) ranges[fill[c]++] = r;
  std::vector<int> outer(d.m + 1, 0), inner;
  for (int c = 0; c < d.m; ++c) {
    auto first = ranges.begin() + count[c], last = ranges.begin() + count[c + 1];
    std::sort(first, last);
    int next = 0;  // rows below it are in the column already
    for (auto r = first; r != last; ++r) {
      for (int i = std::max(r->first, next); i < r->second; ++i) inner.push_back(i);
      next = std::max(next, r->second);
    }
    outer[c + 1] = static_cast<int>(inner.size());
  }
  d.S.resize(d.m, d.m);
  d.S.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), d.S.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), d.S.innerIndexPtr());
  std::fill(d.S.valuePtr(), d.S.valuePtr() + inner.size(), 0.0);
  // Each matrix block column's destination.
  d.column_offset.clear();
  d.coupled_blocks.clear();
  for (size_t k = 0; k < mb.size(); ++k) {
    const BlockSparseMatrix::Block& b = mb[k];
    if (b.rows == 0 || b.cols == 0) continue;
    const int rb = d.row_block[b.row], cb = d.col_block[b.col];
    Impl::Destination& to = d.destination[k];
    to.first = static_cast<int>(d.column_offset.size());
    if (rb >= 0 || cb >= 0) d.pieces[rb >= 0 ? rb : cb].matrix_blocks.push_back(static_cast<int>(k));
    if (rb >= 0 && cb >= 0) {
      const LocalBlock& l = d.blocks[rb];
      to.target = Impl::kLocal;
      to.piece = rb;
      for (int j = 0; j < b.cols; ++j)
        d.column_offset.push_back((b.row - l.first_equation) + l.size * (b.col + j - l.first_unknown));
    } else if (rb >= 0) {
      const LocalBlock& l = d.blocks[rb];
      const int p0 = position(d.pieces[rb].cols, d.reduced_col[b.col]);
      to.target = Impl::kLocalCoupled;
      to.piece = rb;
      for (int j = 0; j < b.cols; ++j) d.column_offset.push_back((b.row - l.first_equation) + l.size * (p0 + j));
    } else if (cb >= 0) {
      const LocalBlock& l = d.blocks[cb];
      const int q0 = position(d.pieces[cb].rows, d.reduced_row[b.row]);
      const int rows = static_cast<int>(d.pieces[cb].rows.size());
      to.target = Impl::kCoupledLocal;
      to.piece = cb;
      for (int j = 0; j < b.cols; ++j) d.column_offset.push_back(q0 + rows * (b.col + j - l.first_unknown));
    } else {
      to.target = Impl::kS;
      d.coupled_blocks.push_back(static_cast<int>(k));
      const int r0 = d.reduced_row[b.row];
      for (int j = 0; j < b.cols; ++j) {
        const int c = d.reduced_col[b.col + j];
        const int* at = std::lower_bound(inner.data() + outer[c], inner.data() + outer[c + 1], r0);
        d.column_offset.push_back(static_cast<int>(at - inner.data()));
      }
    }
  }
  // Each piece's slots and matrices, by the worker that will factorise it
  // (the same contiguous share: its memory is then in that worker's cache).
  auto set_up = [&](int, int b, std::string*) {
    Impl::Piece& p = d.pieces[static_cast<size_t>(b)];
    const int s = d.blocks[static_cast<size_t>(b)].size;
    p.slots.clear();
    // Column-major, as update. A run of consecutive rows is consecutive in
    // S's column too: one bisection per run (a parameter's column holds
    // every row, and a walk from its top per block would cost blocks × rows).
    for (int c : p.cols)
      for (const Range& r : runs[static_cast<size_t>(b)]) {
        const int at = static_cast<int>(
            std::lower_bound(inner.data() + outer[c], inner.data() + outer[c + 1], r.first) - inner.data());
        for (int i = 0; i < r.second - r.first; ++i) p.slots.push_back(at + i);
      }
    p.A_ll.setZero(s, s);
    p.A_lg.setZero(s, static_cast<Eigen::Index>(p.cols.size()));
    p.A_gl.setZero(static_cast<Eigen::Index>(p.rows.size()), s);
    return true;
  };
  run_checked(pool, static_cast<int>(d.blocks.size()), set_up, nullptr);
  d.sparse.analyze(d.S);
  d.valid = true;
  message_.clear();
}

bool CondensedLu::factorize(const BlockSparseMatrix& a, TaskPool* pool) {
  Impl& d = *impl_;
  if (!a.same_structure(d.n, d.analysed)) analyze(a, pool);
  if (!d.valid) return false;  // message_ says why
  // Each matrix block's columns, added into their place: S's here, the
  // local blocks' pieces each by its own task below (a worker then keeps
  // in its cache the blocks it evaluated and the piece it factorises).
  const std::vector<BlockSparseMatrix::Block>& mb = a.blocks();
  auto add = [&](int k, double* base) {
    const BlockSparseMatrix::Block& b = mb[static_cast<size_t>(k)];
    const Impl::Destination& to = d.destination[static_cast<size_t>(k)];
    const double* v = a.values() + b.offset;
    for (int j = 0; j < b.cols; ++j) {
      double* column = base + d.column_offset[to.first + j];
      for (int i = 0; i < b.rows; ++i) column[i] += v[i + b.rows * j];
    }
  };
  double* S = d.S.valuePtr();
  std::fill(S, S + d.S.nonZeros(), 0.0);
  for (int k : d.coupled_blocks) add(k, S);
  auto eliminate = [&](int, int b, std::string* why) {
    Impl::Piece& p = d.pieces[static_cast<size_t>(b)];
    p.A_ll.setZero();
    p.A_lg.setZero();
    p.A_gl.setZero();
    for (int k : p.matrix_blocks) {
      switch (d.destination[static_cast<size_t>(k)].target) {
        case Impl::kLocal: add(k, p.A_ll.data()); break;
        case Impl::kLocalCoupled: add(k, p.A_lg.data()); break;
        case Impl::kCoupledLocal: add(k, p.A_gl.data()); break;
        default: break;
      }
    }
    p.lu.compute(p.A_ll);
    // PartialPivLU does not report singularity: check the pivots.
    const auto pivots = p.lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > 1e-14 * std::max(1.0, pivots.maxCoeff()))) {
      *why = "a condensed block is singular to working precision";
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
    return true;
  };
  if (!run_checked(pool, static_cast<int>(d.pieces.size()), eliminate, &message_)) return false;
  // Neighbouring blocks' updates meet in S: summed here, in block order.
  for (const Impl::Piece& p : d.pieces)
    for (Eigen::Index i = 0; i < p.update.size(); ++i) S[p.slots[i]] -= p.update.data()[i];
  if (!d.sparse.factorize(d.S)) {
    message_ = d.sparse.message();
    return false;
  }
  message_.clear();
  return true;
}

Eigen::VectorXd CondensedLu::solve(const Eigen::VectorXd& rhs, TaskPool* pool) const {
  const Impl& d = *impl_;
  Eigen::VectorXd g(d.m);
  for (int i = 0; i < d.m; ++i) g(i) = rhs(d.coupled_row[i]);
  // Per block, y = A_ll⁻¹ b_l (kept for the back substitution through X)
  // and t = A_gl A_ll⁻¹ b_l; then g = b_g − Σ t in block order.
  auto forward = [&](int, int b, std::string*) {
    const Impl::Piece& p = d.pieces[static_cast<size_t>(b)];
    const auto local = rhs.segment(d.blocks[b].first_equation, d.blocks[b].size);
    if (p.by_rows) {
      p.t.noalias() = p.W * local;
    } else {
      p.y = p.lu.solve(local);
      p.t.noalias() = p.A_gl * p.y;
    }
    return true;
  };
  run_checked(pool, static_cast<int>(d.pieces.size()), forward, nullptr);
  for (const Impl::Piece& p : d.pieces)
    for (size_t i = 0; i < p.rows.size(); ++i) g(p.rows[i]) -= p.t(static_cast<Eigen::Index>(i));
  const Eigen::VectorXd xg = d.sparse.solve(g);
  Eigen::VectorXd x(d.n);
  for (int i = 0; i < d.m; ++i) x(d.coupled_col[i]) = xg(i);
  // x_l = A_ll⁻¹ (b_l − A_lg x_g), each block into its own unknowns.
  auto back = [&](int, int b, std::string*) {
    const Impl::Piece& p = d.pieces[static_cast<size_t>(b)];
    const LocalBlock& l = d.blocks[static_cast<size_t>(b)];
    p.x_g.resize(static_cast<Eigen::Index>(p.cols.size()));
    for (size_t j = 0; j < p.cols.size(); ++j) p.x_g(static_cast<Eigen::Index>(j)) = xg(p.cols[j]);
    if (p.by_rows)
      x.segment(l.first_unknown, l.size) = p.lu.solve(rhs.segment(l.first_equation, l.size) - p.A_lg * p.x_g);
    else
      x.segment(l.first_unknown, l.size) = p.y - p.X * p.x_g;
    return true;
  };
  run_checked(pool, static_cast<int>(d.pieces.size()), back, nullptr);
  return x;
}

}  // namespace libopt
