#pragma once
// One mesh pass of the collocation solve, per formula: the Newton system
// on the mesh, the defect per interval of its converged solution, the
// refined meshes and the solution carried onto them by the formula's
// interpolant. solve_collocation (collocation.cc) runs the passes.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/solvers/task_pool.h"
#include "lobatto.h"

namespace libopt::collocation {

// The defect of each interval, per phase, and the largest; the mesh they
// belong to; and the defect each interval's rounding alone would give
// (empty where a formula does not estimate it).
struct MeshResiduals {
  std::vector<Eigen::VectorXd> interval;  // per phase, per interval
  double max = 0.0;
  std::vector<Eigen::VectorXd> tau;        // per phase, the mesh
  std::vector<Eigen::VectorXd> rounding;   // per phase, per interval
};

// The largest of the intervals' defects, all phases (0 for none).
inline double largest_defect(const std::vector<Eigen::VectorXd>& interval) {
  double m = 0.0;
  for (const Eigen::VectorXd& r : interval)
    for (double v : r) m = std::max(m, v);
  return m;
}

class MeshPass {
 public:
  virtual ~MeshPass() = default;
  virtual NewtonSystem& system() = 0;
  virtual Eigen::VectorXd pack(const MpbvpSolution& s) const = 0;
  virtual MpbvpSolution unpack(const Eigen::VectorXd& z) const = 0;
  // The defect of the converged z per interval (keeps the slopes for carry).
  virtual bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) = 0;
  // New meshes from this pass's defects and, when there was one, the
  // previous pass's (to see how each interval's defect fell when cut).
  virtual std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, const MeshResiduals* previous,
                                              double tol) const = 0;
  // The solution on new meshes, by the scheme's interpolant.
  virtual MpbvpSolution carry(const Eigen::VectorXd& z, const std::vector<Eigen::VectorXd>& meshes) const = 0;
  virtual int rhs_evaluations() const = 0;
  // Unknown points (nodes and stages) of these meshes, all phases.
  virtual int points(const std::vector<Eigen::VectorXd>& meshes) const = 0;
};

// The three-stage formula with the midpoint eliminated (bvp4c); it
// evaluates on `pool` (may be null: the calling thread).
std::unique_ptr<MeshPass> make_simpson_pass(const Mpbvp& problem, const std::vector<Eigen::VectorXd>& meshes,
                                            TaskPool* pool);
// Lobatto IIIA with tableau.stages() = 4 to 6, the interior stages as
// unknowns; it evaluates on `pool` (may be null: the calling thread).
std::unique_ptr<MeshPass> make_stage_pass(const Mpbvp& problem, const LobattoTableau& tableau,
                                          const std::vector<Eigen::VectorXd>& meshes, TaskPool* pool);

}  // namespace libopt::collocation
