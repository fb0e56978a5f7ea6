#include "hermite.h"

namespace libopt::collocation {

Eigen::VectorXd HermiteInterval::value(double s) const {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return h00 * ya + h10 * h * fa + h01 * yb + h11 * h * fb;
}

Eigen::VectorXd HermiteInterval::slope(double s) const {
  const double s2 = s * s;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  return (d00 * ya + d01 * yb) / h + d10 * fa + d11 * fb;
}

}  // namespace libopt::collocation
