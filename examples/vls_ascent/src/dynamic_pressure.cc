#include "dynamic_pressure.h"

#include <algorithm>

#include "libopt/problems/vls/ascent.h"

namespace vls_ascent {

using namespace libopt;

double dynamic_pressure(const vls::Configuration& c, const Eigen::VectorXd& x) {
  vls::AscentPhase phase;
  phase.env = c.environment;
  const Vec<double> xv = x;
  return phase.dynamic_pressure(xv);
}

double max_dynamic_pressure(const vls::Configuration& c, const OcpTrajectory& tr) {
  double q = 0.0;
  for (const PhaseTrajectory& p : tr.phases)
    for (Eigen::Index j = 0; j < p.x.cols(); ++j) q = std::max(q, dynamic_pressure(c, p.x.col(j)));
  return q;
}

}  // namespace vls_ascent
