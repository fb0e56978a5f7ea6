#include "libopt/problems/lqr/finite_horizon.h"

#include <cmath>
#include <stdexcept>

namespace libopt::lqr {
namespace {

struct FixedInitialState {
  Eigen::VectorXd x0;
  int num_constraints() const { return static_cast<int>(x0.size()); }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < x0.size(); ++i) psi(i) = x(i) - x0(i);
  }
};

struct FreeFinalState {
  int num_constraints() const { return 0; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>&, const Vec<T>&, Vec<T>&) const {}
};

}  // namespace

OcpProblem make_finite_horizon_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                       const Eigen::VectorXd& x0, double horizon) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m || x0.size() != n)
    throw std::invalid_argument("finite-horizon LQ: A must be n x n, B n x m, Q n x n, R m x m, x0 of size n");
  if (!(A.allFinite() && B.allFinite() && Q.allFinite() && R.allFinite() && x0.allFinite()))
    throw std::invalid_argument("finite-horizon LQ: data contain NaN or Inf");
  if (!(std::isfinite(horizon) && horizon > 0))
    throw std::invalid_argument("finite-horizon LQ: horizon must be positive");
  OcpProblem ocp;
  PhaseOptions po;
  po.name = "regulation";
  po.state_scale = x0.cwiseAbs().array().max(1e-3 * x0.cwiseAbs().maxCoeff()).matrix();
  ocp.add_phase(make_phase(LinearQuadraticPhase{A, B, Q, R}), po);
  ocp.set_event(0, make_event(FixedInitialState{x0}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(FreeFinalState{}), EventTime::fixed(horizon));
  // Scales: a tenth of the horizon, and the cost of holding x0 that long,
  // so that the scaled costates are of order one.
  ocp.set_time_scale(horizon / 10.0);
  const double hold_cost = 0.5 * x0.dot(Q * x0) * horizon / 10.0;
  ocp.set_cost_scale(hold_cost > 0 ? hold_cost : 1.0);
  return ocp;
}

}  // namespace libopt::lqr
