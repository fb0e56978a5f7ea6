#include "libopt/mpbvp.h"

#include <algorithm>

namespace libopt {

int Mpbvp::num_boundary_conditions() const {
  int rows = num_parameters();
  for (int k = 0; k < num_phases(); ++k) rows += dimension(k);
  return rows;
}

Eigen::VectorXd MpbvpSolution::interpolate(int phase, double tau) const {
  const auto& mesh = phases[phase];
  const Eigen::Index n = mesh.tau.size();
  if (n == 1 || tau <= mesh.tau(0)) return mesh.y.col(0);
  if (tau >= mesh.tau(n - 1)) return mesh.y.col(n - 1);
  const double* begin = mesh.tau.data();
  const Eigen::Index i = std::upper_bound(begin, begin + n, tau) - begin - 1;
  const double w = (tau - mesh.tau(i)) / (mesh.tau(i + 1) - mesh.tau(i));
  return (1.0 - w) * mesh.y.col(i) + w * mesh.y.col(i + 1);
}

std::string MpbvpSolution::check_shape(const Mpbvp& problem) const {
  if (static_cast<int>(phases.size()) != problem.num_phases())
    return "solution has " + std::to_string(phases.size()) + " phases, the problem " +
           std::to_string(problem.num_phases());
  if (parameters.size() != problem.num_parameters())
    return "solution has " + std::to_string(parameters.size()) + " parameters, the problem " +
           std::to_string(problem.num_parameters());
  for (int k = 0; k < problem.num_phases(); ++k) {
    const auto& m = phases[k];
    const std::string where = "phase " + std::to_string(k);
    if (m.tau.size() < 2) return where + ": mesh needs at least two points";
    if (m.y.rows() != problem.dimension(k) || m.y.cols() != m.tau.size())
      return where + ": y must be " + std::to_string(problem.dimension(k)) + " x " +
             std::to_string(m.tau.size());
    if (std::abs(m.tau(0)) > 1e-14 || std::abs(m.tau(m.tau.size() - 1) - 1.0) > 1e-14)
      return where + ": mesh must run from 0 to 1";
    for (Eigen::Index i = 1; i < m.tau.size(); ++i)
      if (!(m.tau(i) > m.tau(i - 1))) return where + ": mesh is not strictly increasing";
    if (!m.y.allFinite()) return where + ": y contains NaN or Inf";
  }
  if (!parameters.allFinite()) return "parameters contain NaN or Inf";
  return "";
}

}  // namespace libopt
