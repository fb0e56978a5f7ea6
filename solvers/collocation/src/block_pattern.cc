#include "block_pattern.h"

#include <algorithm>

namespace libopt::collocation {

int BlockPattern::add(int row, int col, int rows, int cols) {
  blocks_.push_back({row, col, rows, cols, 0});
  return static_cast<int>(blocks_.size()) - 1;
}

void BlockPattern::finalize() {
  // Rows per column by counting: every block's rows over its columns, then
  // each column sorted and merged where blocks overlap.
  std::vector<int> outer(size_ + 1, 0);
  for (const Block& b : blocks_)
    for (int j = 0; j < b.cols; ++j) outer[b.col + j + 1] += b.rows;
  for (int c = 0; c < size_; ++c) outer[c + 1] += outer[c];
  std::vector<int> inner(outer[size_]), fill(outer.begin(), outer.end() - 1);
  for (const Block& b : blocks_)
    for (int j = 0; j < b.cols; ++j)
      for (int i = 0; i < b.rows; ++i) inner[fill[b.col + j]++] = b.row + i;
  int kept = 0;
  for (int c = 0; c < size_; ++c) {
    int* first = inner.data() + outer[c];
    int* last = inner.data() + outer[c + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    outer[c] = kept;
    kept = static_cast<int>(std::copy(first, last, inner.data() + kept) - inner.data());
  }
  outer[size_] = kept;
  inner.resize(kept);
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
