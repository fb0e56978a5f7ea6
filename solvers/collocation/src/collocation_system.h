#pragma once
// The collocation equations of an MPBVP on a fixed mesh, as a NewtonSystem.
// Unknowns z = [y of phase 0 at its nodes, ..., y of phase N-1, P];
// equations: per interval the Lobatto IIIA (Simpson) condition
//   y_{i+1} − y_i − h/6 (F_i + 4 F_m + F_{i+1}) = 0,
//   y_m = (y_i + y_{i+1})/2 − h/8 (F_{i+1} − F_i),
// then the boundary residual g. With a TaskPool, the nodes' and the
// intervals' evaluations run on its threads, each into its own place, and
// the Jacobian is assembled from them in interval order: the same values
// for any thread count.
#include <string>
#include <vector>

#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/solvers/task_pool.h"
#include "point_values.h"

namespace libopt::collocation {

class CollocationSystem final : public NewtonSystem {
 public:
  CollocationSystem(const Mpbvp& problem, std::vector<Eigen::VectorXd> meshes, TaskPool* pool = nullptr);
  int size() const override { return size_; }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) override;
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, Eigen::SparseMatrix<double>& J,
                std::string* error) override;
  std::string equation_name(int i) const override;
  std::string unknown_name(int i) const override;

  Eigen::VectorXd pack(const MpbvpSolution& s) const;
  MpbvpSolution unpack(const Eigen::VectorXd& z) const;
  // F at every node of every phase for z (for interpolation / residuals).
  bool node_slopes(const Eigen::VectorXd& z, std::vector<Eigen::MatrixXd>& F, std::string* error);
  int rhs_evaluations() const { return rhs_evaluations_; }
  int boundary_rows_offset() const { return boundary_offset_; }
  TaskPool* pool() const { return pool_; }

 private:
  // F and, for a Jacobian, ∂F/∂y and ∂F/∂P at a point.
  struct PointRhs {
    Eigen::VectorXd f;
    Eigen::MatrixXd f_y, f_p;
  };
  // An interval's midpoint and its rows' blocks: ∂/∂y_i, ∂/∂y_{i+1}, ∂/∂P.
  struct IntervalRows {
    PointRhs mid;
    Eigen::VectorXd y_mid;
    Eigen::MatrixXd start, end, parameters;
  };
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& R,
                std::vector<Eigen::Triplet<double>>* triplets, std::string* error);
  // Interval i of phase k's residual rows (and blocks) from its nodes' F.
  bool interval_rows(int k, Eigen::Index i, int g, const Eigen::VectorXd& z, const Eigen::VectorXd& P, bool jac,
                     Eigen::VectorXd& R, std::string* error);
  const Mpbvp& problem_;
  std::vector<Eigen::VectorXd> meshes_;
  std::vector<int> offset_;   // first unknown of each phase
  PointLayout layout_;        // the same, for the shared point helpers
  int p_offset_ = 0, boundary_offset_ = 0, size_ = 0;
  int rhs_evaluations_ = 0;
  // Kept between Jacobians: its capacity (MBs on fine meshes) would
  // otherwise be allocated and page-faulted in anew every Newton step.
  std::vector<Eigen::Triplet<double>> triplets_;
  TaskPool* pool_;
  std::vector<IntervalIndex> intervals_;
  std::vector<int> interval_row_;                // each interval's first row
  std::vector<PointRhs> nodes_;                  // kept between evaluations
  std::vector<IntervalRows> rows_;
};

}  // namespace libopt::collocation
