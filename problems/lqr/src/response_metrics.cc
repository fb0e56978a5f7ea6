#include "libopt/problems/lqr/response_metrics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace libopt::lqr {

ResponseAmplitudes response_amplitudes(const std::vector<Eigen::VectorXd>& states,
                                       const Eigen::MatrixXd& K) {
  if (states.empty()) throw std::invalid_argument("response_amplitudes: no samples");
  const Eigen::Index n = states.front().size();
  if (K.cols() != n)
    throw std::invalid_argument("response_amplitudes: K has " + std::to_string(K.cols()) +
                                " columns, the states " + std::to_string(n) + " entries");
  Eigen::VectorXd x_min = states.front(), x_max = states.front();
  Eigen::VectorXd u0 = -K * states.front();
  Eigen::VectorXd u_min = u0, u_max = u0;
  for (const auto& x : states) {
    if (x.size() != n) throw std::invalid_argument("response_amplitudes: samples differ in size");
    const Eigen::VectorXd u = -K * x;
    x_min = x_min.cwiseMin(x);
    x_max = x_max.cwiseMax(x);
    u_min = u_min.cwiseMin(u);
    u_max = u_max.cwiseMax(u);
  }
  return {x_max - x_min, u_max - u_min};
}

Eigen::VectorXd initial_control(const Eigen::MatrixXd& K, const Eigen::VectorXd& x0) {
  return -K * x0;
}

double settling_horizon(const Eigen::VectorXcd& closed_loop_eigenvalues, double decay_factor) {
  if (!(decay_factor > 1)) throw std::invalid_argument("settling_horizon: decay_factor must be > 1");
  if (closed_loop_eigenvalues.size() == 0)
    throw std::invalid_argument("settling_horizon: no eigenvalues");
  double slowest = closed_loop_eigenvalues(0).real();
  for (Eigen::Index i = 0; i < closed_loop_eigenvalues.size(); ++i)
    slowest = std::max(slowest, closed_loop_eigenvalues(i).real());
  if (!(slowest < 0))
    throw std::invalid_argument("settling_horizon: the closed loop is not asymptotically stable");
  return std::log(decay_factor) / -slowest;
}

}  // namespace libopt::lqr
