#pragma once
// A phase's control history u(t) through the trajectory's points, for
// re-simulation, with angle controls (PhaseOptions::angle_controls)
// unwrapped along the phase first so that a 2π branch change is not flown
// as a turn. Points that come in (node, midpoint, node) triples — the
// direct path's Hermite–Simpson mesh — are interpolated by the quadratic
// through each triple, the control the NLP itself integrated; other meshes
// by C¹ piecewise cubics (Catmull–Rom slopes). Unit-norm control groups
// (PhaseOptions::unit_vector_controls) are renormalised after interpolation.
#include <vector>

#include <Eigen/Core>

#include "libopt/ocp.h"
#include "libopt/trajectory.h"

namespace libopt {

class ControlHistory {
 public:
  ControlHistory(const OcpProblem& problem, int phase, const PhaseTrajectory& trajectory);
  // Clamped to the phase's time span and to the control bounds.
  Eigen::VectorXd operator()(double t) const;

 private:
  Eigen::VectorXd interpolate(double t) const;  // before renormalising groups
  Eigen::VectorXd t_;
  Eigen::MatrixXd u_;  // controls × points (unwrapped)
  Eigen::VectorXd lower_, upper_;
  bool triples_ = false;
  std::vector<std::vector<int>> groups_;  // unit-norm control groups
};

}  // namespace libopt
