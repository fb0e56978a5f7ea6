#pragma once
// A square sparse matrix made of dense blocks at fixed places (the
// block-sparse layout of Ceres' Schur solvers). The structure is declared
// once per pattern; each block's values are stored together, column-major,
// and rewritten in place at every Jacobian. Whoever factorises it works
// block by block (CondensedLu: a block column is one contiguous copy),
// never entry by entry, and finds a changed pattern by comparing blocks.
//
//   BlockSparseMatrix J(n);
//   int a = J.add_block(row, col, rows, cols);   // once per block, any order
//   J.set_zero();  J.block(a) = value;          // every Jacobian
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace libopt {

class BlockSparseMatrix {
 public:
  struct Block {
    int row = 0, col = 0, rows = 0, cols = 0;
    int offset = 0;  // of its first value
  };
  BlockSparseMatrix() = default;
  explicit BlockSparseMatrix(int size) : size_(size) {}
  // Declares a rows × cols block at (row, col), zero; returns its id.
  // Blocks may overlap: their values add up. A block outside the matrix is
  // kept and reported by whoever factorises it.
  int add_block(int row, int col, int rows, int cols);
  // Room for this many blocks and values in all (no reallocation while
  // they are added).
  void reserve(size_t blocks, size_t values);
  int size() const { return size_; }
  const std::vector<Block>& blocks() const { return blocks_; }
  Eigen::Map<Eigen::MatrixXd> block(int id);
  Eigen::Map<const Eigen::MatrixXd> block(int id) const;
  const double* values() const { return values_.data(); }
  void set_zero();
  // The same blocks in the same places (the values aside), as another
  // matrix's or a size and blocks kept from one.
  bool same_structure(const BlockSparseMatrix& other) const { return same_structure(other.size_, other.blocks_); }
  bool same_structure(int size, const std::vector<Block>& blocks) const;
  // As a compressed sparse matrix (diagnostics and the uncondensed paths;
  // entries outside the matrix left out).
  Eigen::SparseMatrix<double> to_sparse() const;

 private:
  int size_ = 0;
  std::vector<Block> blocks_;
  std::vector<double> values_;
};

}  // namespace libopt
