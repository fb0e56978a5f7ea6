#include "block_pattern.h"

#include <algorithm>
#include <utility>

namespace libopt::collocation {

int BlockPattern::add(int row, int col, int rows, int cols) {
  blocks_.push_back({row, col, rows, cols, 0});
  return static_cast<int>(blocks_.size()) - 1;
}

void BlockPattern::finalize() {
  // Each block puts a range of consecutive rows in each of its columns:
  // per column, its ranges sorted by first row (a handful) and merged into
  // sorted, distinct rows. No sort of the rows themselves.
  std::vector<int> range_outer(size_ + 1, 0);
  for (const Block& b : blocks_)
    for (int j = 0; j < b.cols; ++j) ++range_outer[b.col + j + 1];
  for (int c = 0; c < size_; ++c) range_outer[c + 1] += range_outer[c];
  std::vector<std::pair<int, int>> ranges(range_outer[size_]);  // [first, last) rows
  std::vector<int> fill(range_outer.begin(), range_outer.end() - 1);
  for (const Block& b : blocks_)
    for (int j = 0; j < b.cols; ++j) ranges[fill[b.col + j]++] = {b.row, b.row + b.rows};
  size_t entries = 0;  // with repeats where blocks overlap
  for (const Block& b : blocks_) entries += static_cast<size_t>(b.rows) * static_cast<size_t>(b.cols);
  std::vector<int> outer(size_ + 1, 0), inner;
  inner.reserve(entries);
  for (int c = 0; c < size_; ++c) {
    auto first = ranges.begin() + range_outer[c], last = ranges.begin() + range_outer[c + 1];
    std::sort(first, last);
    int next = 0;  // rows below it are in the column already
    for (auto r = first; r != last; ++r) {
      for (int i = std::max(r->first, next); i < r->second; ++i) inner.push_back(i);
      next = std::max(next, r->second);
    }
    outer[c + 1] = static_cast<int>(inner.size());
  }
  pattern_.resize(size_, size_);
  pattern_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern_.innerIndexPtr());
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + inner.size(), 0.0);
  slot_.clear();
  for (Block& b : blocks_) {
    b.slots = static_cast<int>(slot_.size());
    for (int j = 0; j < b.cols; ++j) {
      const int c = b.col + j;
      // A block's rows are consecutive, so they are consecutive in its columns.
      const int* at = std::lower_bound(inner.data() + outer[c], inner.data() + outer[c + 1], b.row);
      slot_.push_back(static_cast<int>(at - inner.data()));
    }
  }
}

void BlockPattern::clear_values(Eigen::SparseMatrix<double>& J) const {
  const bool same = J.rows() == size_ && J.cols() == size_ && J.isCompressed() &&
                    J.nonZeros() == pattern_.nonZeros();
  if (!same) J = pattern_;
  std::fill(J.valuePtr(), J.valuePtr() + J.nonZeros(), 0.0);
}

bool BlockPattern::add_to(Eigen::SparseMatrix<double>& J, int id, const Eigen::Ref<const Eigen::MatrixXd>& value) const {
  const Block& b = blocks_[id];
  if (value.size() == 0) return true;  // a block the problem leaves empty (no dependence)
  if (value.rows() != b.rows || value.cols() != b.cols) return false;
  double* v = J.valuePtr();
  for (int j = 0; j < b.cols; ++j) {
    double* column = v + slot_[b.slots + j];
    for (int i = 0; i < b.rows; ++i) column[i] += value(i, j);
  }
  return true;
}

}  // namespace libopt::collocation
