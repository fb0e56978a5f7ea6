#include "libopt/problems/lqr/response_metrics.h"

#include <cmath>

#include <catch2/catch.hpp>

using namespace libopt::lqr;

TEST_CASE("amplitudes are max minus min of states and of u = -Kx (eq. 4.1)") {
  const std::vector<Eigen::VectorXd> states = {Eigen::Vector2d(1, 0), Eigen::Vector2d(-2, 3),
                                               Eigen::Vector2d(0.5, -1)};
  const Eigen::MatrixXd K = (Eigen::MatrixXd(1, 2) << 2, 1).finished();
  const auto a = response_amplitudes(states, K);
  CHECK(a.state == Eigen::Vector2d(3, 4));
  // u = −(2x₁ + x₂) = −2, 1, 0  →  Δu = 3.
  CHECK(a.control(0) == 3.0);
  CHECK(initial_control(K, states[0])(0) == -2.0);
  CHECK_THROWS_WITH(response_amplitudes({}, K), "response_amplitudes: no samples");
  CHECK_THROWS_WITH(response_amplitudes(states, Eigen::MatrixXd::Ones(1, 3)),
                    "response_amplitudes: K has 3 columns, the states 2 entries");
}

TEST_CASE("settling horizon from the slowest closed-loop mode") {
  Eigen::VectorXcd poles(3);
  poles << std::complex<double>(-0.5, 1), std::complex<double>(-0.5, -1), -2.0;
  CHECK(settling_horizon(poles, 1e6) == Approx(std::log(1e6) / 0.5));
  poles(2) = 0.1;
  CHECK_THROWS_WITH(settling_horizon(poles, 1e6),
                    "settling_horizon: the closed loop is not asymptotically stable");
}
