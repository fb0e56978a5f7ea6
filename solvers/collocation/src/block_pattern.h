#pragma once
// A sparse matrix made of dense blocks at fixed places, filled in place.
// The collocation Jacobians have the same blocks at every Newton step, so
// the compressed-column pattern is built once per mesh and each step only
// writes values: no triplets, no sort, no allocation, and a pattern that
// never changes (zeros inside a block stay stored), so the factorisation's
// symbolic analysis is done once per mesh.
//
//   BlockPattern p(n);
//   int a = p.add(row, col, rows, cols);   // once per block, any order
//   p.finalize();
//   p.clear_values(J);  p.add_to(J, a, block);   // every step
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace libopt::collocation {

class BlockPattern {
 public:
  explicit BlockPattern(int size) : size_(size) {}
  // Declares a rows × cols block at (row, col); returns its id. Blocks may
  // overlap: their values add up.
  int add(int row, int col, int rows, int cols);
  void finalize();
  // J with the pattern's structure and all values zero (J is reshaped only
  // when its structure differs, i.e. on first use).
  void clear_values(Eigen::SparseMatrix<double>& J) const;
  // J(block) += value; false (nothing written) when value has another
  // shape than declared. An empty value adds nothing.
  bool add_to(Eigen::SparseMatrix<double>& J, int id, const Eigen::Ref<const Eigen::MatrixXd>& value) const;

 private:
  struct Block {
    int row, col, rows, cols;
    int slots;  // first entry of slot_ for this block: one per column
  };
  int size_;
  std::vector<Block> blocks_;
  std::vector<int> slot_;  // per block and column: the value index of its first row
  Eigen::SparseMatrix<double> pattern_;
};

}  // namespace libopt::collocation
