#include "point_values.h"

#include <algorithm>

namespace libopt::collocation {

PointLayout lay_out(const Mpbvp& problem, std::vector<Eigen::VectorXd> points) {
  PointLayout l;
  l.points = std::move(points);
  int off = 0;
  l.first_point.push_back(0);
  for (int k = 0; k < problem.num_phases(); ++k) {
    l.offset.push_back(off);
    off += problem.dimension(k) * static_cast<int>(l.points[k].size());
    l.first_point.push_back(l.first_point.back() + static_cast<int>(l.points[k].size()));
  }
  l.size = off + problem.num_parameters();
  return l;
}

int PointLayout::phase_of_point(int q) const {
  return static_cast<int>(std::upper_bound(first_point.begin(), first_point.end(), q) - first_point.begin()) - 1;
}

std::vector<IntervalIndex> intervals_of(const std::vector<Eigen::VectorXd>& meshes) {
  std::vector<IntervalIndex> out;
  for (size_t k = 0; k < meshes.size(); ++k)
    for (Eigen::Index i = 0; i + 1 < meshes[k].size(); ++i) out.push_back({static_cast<int>(k), i});
  return out;
}

Eigen::VectorXd pack(const Mpbvp& problem, const PointLayout& l, const MpbvpSolution& s) {
  Eigen::VectorXd z(l.size);
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    for (Eigen::Index j = 0; j < l.points[k].size(); ++j)
      z.segment(l.offset[k] + d * j, d) = s.interpolate(k, l.points[k](j));
  }
  z.tail(problem.num_parameters()) = s.parameters;
  return z;
}

MpbvpSolution unpack(const Mpbvp& problem, const PointLayout& l, const Eigen::VectorXd& z) {
  MpbvpSolution s;
  for (int k = 0; k < problem.num_phases(); ++k) {
    MpbvpPhaseMesh mesh;
    mesh.tau = l.points[k];
    mesh.y = Eigen::Map<const Eigen::MatrixXd>(z.data() + l.offset[k], problem.dimension(k), l.points[k].size());
    s.phases.push_back(std::move(mesh));
  }
  s.parameters = z.tail(problem.num_parameters());
  return s;
}

bool slopes(const Mpbvp& problem, const PointLayout& l, const Eigen::VectorXd& z, std::vector<Eigen::MatrixXd>& F,
            int* evaluations, TaskPool* pool, std::string* error) {
  const Eigen::VectorXd P = z.tail(problem.num_parameters());
  F.resize(problem.num_phases());
  for (int k = 0; k < problem.num_phases(); ++k) F[k].resize(problem.dimension(k), l.points[k].size());
  std::vector<Eigen::VectorXd> f(static_cast<size_t>(workers_of(pool)));
  auto at_point = [&](int worker, int q, std::string* why) {
    const int k = l.phase_of_point(q);
    const int d = problem.dimension(k), j = q - l.first_point[k];
    Eigen::VectorXd& fw = f[static_cast<size_t>(worker)];
    if (!problem.rhs(k, l.points[k](j), z.segment(l.offset[k] + d * j, d), P, fw, nullptr, nullptr, why))
      return false;
    F[k].col(j) = fw;
    return true;
  };
  *evaluations += l.num_points();
  return run_checked(pool, l.num_points(), at_point, error);
}

bool boundary_at_ends(const Mpbvp& problem, const PointLayout& l, const Eigen::VectorXd& z, Eigen::VectorXd& g,
                      BoundaryJacobian* bj, std::string* error) {
  const int N = problem.num_phases();
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  for (int k = 0; k < N; ++k) {
    const int d = problem.dimension(k);
    ya[k] = z.segment(l.offset[k], d);
    yb[k] = z.segment(l.offset[k] + d * static_cast<int>(l.points[k].size() - 1), d);
  }
  return problem.boundary(ya, yb, z.tail(problem.num_parameters()), g, bj, error);
}

std::string point_unknown_name(const Mpbvp& problem, const PointLayout& l, int i, const char* what) {
  const int end = l.size - problem.num_parameters();
  if (i >= end) return problem.parameter_name(i - end);
  for (int k = problem.num_phases() - 1; k >= 0; --k) {
    if (i >= l.offset[k]) {
      const int d = problem.dimension(k);
      return problem.component_name(k, (i - l.offset[k]) % d) + " at " + what + " " +
             std::to_string((i - l.offset[k]) / d) + " of phase " + std::to_string(k);
    }
  }
  return "";
}

bool locate_row(const Mpbvp& problem, const PointLayout& l, int i, int* phase, int* group, int* component) {
  int row = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    const int rows = d * static_cast<int>(l.points[k].size() - 1);
    if (i < row + rows) {
      *phase = k;
      *group = (i - row) / d;
      *component = (i - row) % d;
      return true;
    }
    row += rows;
  }
  return false;
}

}  // namespace libopt::collocation
