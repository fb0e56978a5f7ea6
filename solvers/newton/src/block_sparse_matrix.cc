#include "libopt/solvers/block_sparse_matrix.h"

namespace libopt {

int BlockSparseMatrix::add_block(int row, int col, int rows, int cols) {
  const int offset = static_cast<int>(values_.size());
  blocks_.push_back({row, col, rows, cols, offset});
  // A negative extent (reported by the factorisation) holds no values.
  if (rows > 0 && cols > 0) values_.resize(values_.size() + static_cast<size_t>(rows) * static_cast<size_t>(cols), 0.0);
  return static_cast<int>(blocks_.size()) - 1;
}

void BlockSparseMatrix::reserve(size_t blocks, size_t values) {
  blocks_.reserve(blocks);
  values_.reserve(values);
}

Eigen::Map<Eigen::MatrixXd> BlockSparseMatrix::block(int id) {
  const Block& b = blocks_[id];
  return Eigen::Map<Eigen::MatrixXd>(values_.data() + b.offset, b.rows, b.cols);
}

Eigen::Map<const Eigen::MatrixXd> BlockSparseMatrix::block(int id) const {
  const Block& b = blocks_[id];
  return Eigen::Map<const Eigen::MatrixXd>(values_.data() + b.offset, b.rows, b.cols);
}

void BlockSparseMatrix::set_zero() { std::fill(values_.begin(), values_.end(), 0.0); }

bool BlockSparseMatrix::same_structure(int size, const std::vector<Block>& blocks) const {
  if (size_ != size || blocks_.size() != blocks.size()) return false;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const Block &a = blocks_[i], &b = blocks[i];
    if (a.row != b.row || a.col != b.col || a.rows != b.rows || a.cols != b.cols) return false;
  }
  return true;
}

Eigen::SparseMatrix<double> BlockSparseMatrix::to_sparse() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(values_.size());
  for (const Block& b : blocks_)
    for (int j = 0; j < b.cols; ++j)
      for (int i = 0; i < b.rows; ++i) {
        const int r = b.row + i, c = b.col + j;
        if (r >= 0 && r < size_ && c >= 0 && c < size_) t.emplace_back(r, c, values_[b.offset + i + b.rows * j]);
      }
  Eigen::SparseMatrix<double> s(size_, size_);
  s.setFromTriplets(t.begin(), t.end());
  s.makeCompressed();
  return s;
}

}  // namespace libopt
