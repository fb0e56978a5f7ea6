#pragma once
// The collocation equations of an MPBVP for an s-stage Lobatto IIIA
// formula (s = 4, 5, 6) on a fixed mesh of intervals, as a NewtonSystem. The
// interior stage values are unknowns beside the nodes: z = [y at every
// point of phase 0 (nodes and stages, in τ order), ..., phase N-1, P]. Per
// interval [τ_i, τ_i + h] with points Y_0 … Y_{s-1} (Y_0, Y_{s-1} the
// nodes) and slopes F_l = F(τ_i + c_l h, Y_l):
//   Y_j − Y_0 − h Σ_l a_jl F_l = 0,   j = 1 … s−1,
// then the boundary residual g. The Jacobian is block-banded: each
// interval's rows touch only its own s points and P. With a TaskPool, the
// points' right-hand sides and the intervals' rows are evaluated on its
// threads, each into its own place: the same values for any thread count.
#include <string>
#include <vector>

#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/solvers/task_pool.h"
#include "lobatto.h"
#include "point_values.h"

namespace libopt::collocation {

// Every point's τ (the interval ends and the stages between) of a mesh.
Eigen::VectorXd stage_points(const LobattoTableau& tableau, const Eigen::VectorXd& mesh);

class StageSystem final : public NewtonSystem {
 public:
  // meshes: the interval ends of each phase (τ from 0 to 1). pool: where
  // to evaluate (null: on the calling thread).
  StageSystem(const Mpbvp& problem, const LobattoTableau& tableau, std::vector<Eigen::VectorXd> meshes,
              TaskPool* pool = nullptr);
  int size() const override { return size_; }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) override;
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, Eigen::SparseMatrix<double>& J,
                std::string* error) override;
  // Each interval's interior stages with their stage equations: Newton
  // condenses them, so the sparse LU sees only the nodes and P.
  std::vector<LocalBlock> local_blocks() const override;
  // The Jacobian as its d × d blocks (one per stage equation and point of
  // an interval, the parameter and boundary blocks beside them), in
  // place: Newton's condensation copies them block by block.
  bool block_jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix& J,
                      std::string* error) override;
  std::string equation_name(int i) const override;
  std::string unknown_name(int i) const override;

  // Every point's τ (nodes and stages) of phase k.
  const Eigen::VectorXd& points(int k) const { return points_[k]; }
  Eigen::VectorXd pack(const MpbvpSolution& s) const;
  // The solution at every point (nodes and stages).
  MpbvpSolution unpack(const Eigen::VectorXd& z) const;
  // F at every point of every phase.
  bool slopes(const Eigen::VectorXd& z, std::vector<Eigen::MatrixXd>& F, std::string* error);
  // The collocation polynomial of interval i of phase k at θ ∈ [0, 1] and
  // its derivative, from z and the slopes F.
  void polynomial(int k, Eigen::Index i, double theta, const Eigen::VectorXd& z,
                  const std::vector<Eigen::MatrixXd>& F, Eigen::VectorXd* u, Eigen::VectorXd* du) const;
  const std::vector<Eigen::VectorXd>& meshes() const { return meshes_; }
  int rhs_evaluations() const { return rhs_evaluations_; }
  TaskPool* pool() const { return pool_; }

 private:
  // An interval of the mesh, all phases in turn.
  struct Interval {
    int phase, index;  // of the interval within its phase
    int row;           // its first stage equation
    int block;         // its first block in structure_
  };
  // R, and when J is set (holding the structure, values zero) its values.
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix* J, std::string* error);
  // The stage equations of one interval from the points' F (and ∂F).
  bool assemble(const Interval& in, const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix* J,
                std::string* error) const;
  const Mpbvp& problem_;
  const LobattoTableau& tableau_;
  std::vector<Eigen::VectorXd> meshes_, points_;
  std::vector<int> offset_;  // first unknown of each phase
  PointLayout layout_;       // the same, for the shared point helpers
  int p_offset_ = 0, boundary_offset_ = 0, size_ = 0;
  int rhs_evaluations_ = 0;
  BlockSparseMatrix structure_;  // the Jacobian's blocks, values zero
  TaskPool* pool_;
  std::vector<Interval> intervals_;
  int boundary_block_ = 0;  // the first boundary block in structure_, after the intervals'
  // F, ∂F/∂y and ∂F/∂P at every point, all phases in turn (kept between
  // evaluations: no allocation once sized).
  std::vector<Eigen::VectorXd> f_;
  std::vector<Eigen::MatrixXd> f_y_, f_p_;
};

}  // namespace libopt::collocation
