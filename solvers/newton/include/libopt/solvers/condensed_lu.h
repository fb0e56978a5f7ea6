#pragma once
// Sparse LU with static condensation: unknowns that appear only in their
// own small group of equations (a collocation interval's interior stages)
// are eliminated block by block with dense LU, and the Schur complement
// on the remaining unknowns is factorised by SparseLu. The solve is exact
// (block Gaussian elimination), so Newton's iterates are those of the full
// factorisation up to rounding; the sparse factorisation only sees the
// coupled unknowns, a fraction of the system, and no fill from the blocks.
// The matrix comes as dense blocks (block_sparse_matrix.h): the analysis
// and the copy into the pieces go block by block, not entry by entry.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "libopt/solvers/block_sparse_matrix.h"
#include "libopt/solvers/sparse_lu.h"

namespace libopt {

class TaskPool;

// `size` unknowns from first_unknown, eliminated with as many equations
// from first_equation. They may appear in those equations and in coupled
// ones (rows of no block), never in another block's; the block's
// equations may involve any coupled unknown.
struct LocalBlock {
  int first_unknown = 0;
  int first_equation = 0;
  int size = 0;
};

class CondensedLu {
 public:
  CondensedLu(std::vector<LocalBlock> blocks, SparseLuBackend backend);
  ~CondensedLu();
  CondensedLu(const CondensedLu&) = delete;
  CondensedLu& operator=(const CondensedLu&) = delete;
  // Index maps, each matrix block's destination and the Schur
  // complement's pattern. Local blocks outside the matrix or overlapping
  // each other, and matrix blocks outside it, straddling a local block's
  // edge or tying a local block's unknowns to another's equations, are
  // reported by the next factorize (false, with message()). With a pool,
  // the local blocks' part runs on its threads.
  void analyze(const BlockSparseMatrix& a, TaskPool* pool = nullptr);
  // Dense block LUs and the sparse Schur complement's; false (with
  // message()) when a block or the complement is singular. A structure
  // other than the analysed one (other blocks) is analysed first. With a
  // pool, the blocks' LUs and Schur updates run on its threads; the
  // updates are summed into the complement in block order, so the
  // factors are the same, bit for bit, for any thread count.
  bool factorize(const BlockSparseMatrix& a, TaskPool* pool = nullptr);
  // A⁻¹ b from the last factorisation; with a pool, the blocks' parts run
  // on its threads (the same result for any count). One solve at a time.
  Eigen::VectorXd solve(const Eigen::VectorXd& b, TaskPool* pool = nullptr) const;
  const std::string& message() const { return message_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string message_;
};

}  // namespace libopt
