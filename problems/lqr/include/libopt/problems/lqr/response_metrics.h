#pragma once
// Numbers the rendezvous thesis reports for a closed-loop response
// (Tables 4–7): the initial control u(0) = −Kx0 and the amplitude
// Δ = |max − min| of every state and control over the response (eq. 4.1).

#include <vector>

#include <Eigen/Dense>

namespace libopt::lqr {

struct ResponseAmplitudes {
  Eigen::VectorXd state;    // Δ of each state, in state order
  Eigen::VectorXd control;  // Δ of each input of u = −Kx, in input order
};

// Amplitudes over the sampled trajectory `states` (all of one size) under the
// state feedback u = −Kx. Throws std::invalid_argument if empty or mis-sized.
ResponseAmplitudes response_amplitudes(const std::vector<Eigen::VectorXd>& states,
                                       const Eigen::MatrixXd& K);

// u(0) = −K x0.
Eigen::VectorXd initial_control(const Eigen::MatrixXd& K, const Eigen::VectorXd& x0);

// A horizon over which a stable linear response has settled: the slowest
// mode, Re λ = −σ, has decayed by `decay_factor` (t = ln(decay_factor)/σ).
// Throws std::invalid_argument if some eigenvalue is not in the open left
// half-plane or decay_factor ≤ 1.
double settling_horizon(const Eigen::VectorXcd& closed_loop_eigenvalues, double decay_factor);

}  // namespace libopt::lqr
