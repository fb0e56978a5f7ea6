#pragma once
// Cubic Hermite interpolation on one interval [τ_a, τ_a + h] from the end
// values and slopes: the C¹ interpolant of the Lobatto IIIA collocation.
#include <Eigen/Core>

namespace libopt::collocation {

struct HermiteInterval {
  const Eigen::VectorXd& ya;
  const Eigen::VectorXd& yb;
  const Eigen::VectorXd& fa;
  const Eigen::VectorXd& fb;
  double h;
  // S(τ_a + s h) and S'(τ_a + s h) for s in [0, 1].
  Eigen::VectorXd value(double s) const;
  Eigen::VectorXd slope(double s) const;
};

}  // namespace libopt::collocation
