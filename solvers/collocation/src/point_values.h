#pragma once
// The unknowns of a collocation system as values at points: z holds y of
// phase k at its points (in τ order) from offset[k], then the parameters.
// Shared by the three-stage system (points = mesh nodes) and the
// stage systems (points = nodes and interior stages).
#include <string>
#include <vector>

#include "libopt/mpbvp.h"
#include "libopt/solvers/task_pool.h"

namespace libopt::collocation {

struct PointLayout {
  std::vector<Eigen::VectorXd> points;  // per phase
  std::vector<int> offset;              // first unknown of each phase
  // Every phase's first point among all points, all phases in turn (the
  // index the parallel evaluations run over), and the count at the end.
  std::vector<int> first_point;
  int size = 0;                         // all unknowns, parameters included
  int num_points() const { return first_point.back(); }
  // The phase of point q (0 ≤ q < num_points()); its index there is
  // q − first_point[phase].
  int phase_of_point(int q) const;
};

// An interval of a mesh: its phase and its index there.
struct IntervalIndex {
  int phase;
  Eigen::Index index;
};
// Every interval of `meshes` (interval ends per phase), all phases in turn.
std::vector<IntervalIndex> intervals_of(const std::vector<Eigen::VectorXd>& meshes);

// Lays out `points` for `problem` (offsets and size).
PointLayout lay_out(const Mpbvp& problem, std::vector<Eigen::VectorXd> points);
// s (any mesh, interpolated piecewise linearly) at the layout's points.
Eigen::VectorXd pack(const Mpbvp& problem, const PointLayout& layout, const MpbvpSolution& s);
// z as a solution on the layout's points.
MpbvpSolution unpack(const Mpbvp& problem, const PointLayout& layout, const Eigen::VectorXd& z);
// F at every point of every phase (on the pool's threads when it is set,
// each into its own column); counts the evaluations.
bool slopes(const Mpbvp& problem, const PointLayout& layout, const Eigen::VectorXd& z,
            std::vector<Eigen::MatrixXd>& F, int* evaluations, TaskPool* pool, std::string* error);
// The boundary residual g at z's phase ends, and its Jacobian when `bj`
// is set.
bool boundary_at_ends(const Mpbvp& problem, const PointLayout& layout, const Eigen::VectorXd& z, Eigen::VectorXd& g,
                      BoundaryJacobian* bj, std::string* error);
// "y[i] at node j of phase k" for unknown i (what = "node"), the
// parameter's name beyond the points.
std::string point_unknown_name(const Mpbvp& problem, const PointLayout& layout, int i, const char* what);
// The collocation rows come d per point after the first, phase by phase:
// row i's phase, its index among the phase's (points − 1) row groups and
// its component. False for a row beyond them (a boundary condition).
bool locate_row(const Mpbvp& problem, const PointLayout& layout, int i, int* phase, int* group, int* component);

}  // namespace libopt::collocation
