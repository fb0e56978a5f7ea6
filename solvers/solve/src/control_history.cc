#include "control_history.h"

#include <algorithm>
#include <cmath>

namespace libopt {

ControlHistory::ControlHistory(const OcpProblem& problem, int phase, const PhaseTrajectory& p)
    : t_(p.t), u_(p.u) {
  const PhaseOptions& o = problem.phase_options(phase);
  for (Eigen::Index c = 0; c < u_.rows(); ++c) {
    if (c >= static_cast<Eigen::Index>(o.angle_controls.size()) || !o.angle_controls[c]) continue;
    for (Eigen::Index j = 1; j < u_.cols(); ++j)
      u_(c, j) = u_(c, j - 1) + std::remainder(u_(c, j) - u_(c, j - 1), 2 * M_PI);
  }
  const Eigen::Index P = t_.size();
  triples_ = P >= 3 && P % 2 == 1;
  for (Eigen::Index j = 1; j < P && triples_; j += 2)
    triples_ = std::abs(t_(j) - 0.5 * (t_(j - 1) + t_(j + 1))) <= 1e-9 * (1.0 + std::abs(t_(j))) &&
               t_(j + 1) > t_(j - 1);
  const int m = problem.num_controls(phase);
  lower_ = o.control_lower.size() ? o.control_lower
                                  : Eigen::VectorXd::Constant(m, -std::numeric_limits<double>::infinity());
  upper_ = o.control_upper.size() ? o.control_upper
                                  : Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity());
  groups_ = o.unit_vector_controls;
}

Eigen::VectorXd ControlHistory::operator()(double t) const {
  Eigen::VectorXd u = interpolate(t);
  // Unit-norm groups: the interpolant of unit vectors is shorter between
  // the points; the direction is what the statement flies.
  for (const std::vector<int>& g : groups_) {
    double norm = 0.0;
    for (int c : g) norm += u(c) * u(c);
    norm = std::sqrt(norm);
    if (norm > 0)
      for (int c : g) u(c) /= norm;
  }
  return u;
}

Eigen::VectorXd ControlHistory::interpolate(double t) const {
  const Eigen::Index n = t_.size(), m = u_.rows();
  Eigen::VectorXd out(m);
  if (m == 0) return out;
  if (n == 1) return u_.col(0);
  const double* b = t_.data();
  Eigen::Index i = std::upper_bound(b, b + n, t) - b - 1;
  i = std::clamp<Eigen::Index>(i, 0, n - 2);
  if (triples_) {
    // Lagrange quadratic through the triple (a, a + 1, a + 2) holding t.
    const Eigen::Index a = i - i % 2;
    const double t0 = t_(a), t1 = t_(a + 1), t2 = t_(a + 2), tc = std::clamp(t, t0, t2);
    const double l0 = (tc - t1) * (tc - t2) / ((t0 - t1) * (t0 - t2));
    const double l1 = (tc - t0) * (tc - t2) / ((t1 - t0) * (t1 - t2));
    const double l2 = (tc - t0) * (tc - t1) / ((t2 - t0) * (t2 - t1));
    for (Eigen::Index c = 0; c < m; ++c)
      out(c) = std::clamp(l0 * u_(c, a) + l1 * u_(c, a + 1) + l2 * u_(c, a + 2), lower_(c), upper_(c));
    return out;
  }
  // Coincident points (a zero-length interval) carry no slope information.
  const double h = t_(i + 1) - t_(i);
  const double s = h > 0 ? std::clamp((t - t_(i)) / h, 0.0, 1.0) : 0.0;
  auto slope = [&](Eigen::Index j, Eigen::Index c) {
    const Eigen::Index a = std::max<Eigen::Index>(j - 1, 0), z = std::min<Eigen::Index>(j + 1, n - 1);
    const double dt = t_(z) - t_(a);
    return dt > 0 ? (u_(c, z) - u_(c, a)) / dt : 0.0;
  };
  const double s2 = s * s, s3 = s2 * s;
  for (Eigen::Index c = 0; c < m; ++c) {
    const double v = (2 * s3 - 3 * s2 + 1) * u_(c, i) + (s3 - 2 * s2 + s) * h * slope(i, c) +
                     (-2 * s3 + 3 * s2) * u_(c, i + 1) + (s3 - s2) * h * slope(i + 1, c);
    out(c) = std::clamp(v, lower_(c), upper_(c));
  }
  return out;
}

}  // namespace libopt
