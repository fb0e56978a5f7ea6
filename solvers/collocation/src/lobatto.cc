#include "lobatto.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace libopt::collocation {

LobattoTableau::LobattoTableau(int stages) {
  // Interior nodes: the roots of P'_{s-1} mapped to [0, 1].
  switch (stages) {
    case 3: c_ = Eigen::Vector3d(0.0, 0.5, 1.0); break;
    case 4: {
      const double d = 0.5 / std::sqrt(5.0);
      c_ = Eigen::Vector4d(0.0, 0.5 - d, 0.5 + d, 1.0);
      break;
    }
    case 5: {
      const double d = 0.5 * std::sqrt(3.0 / 7.0);
      c_.resize(5);
      c_ << 0.0, 0.5 - d, 0.5, 0.5 + d, 1.0;
      break;
    }
    case 6: {
      // The roots of P'_5: ±sqrt(1/3 ∓ 2√7/21) on [−1, 1].
      const double r = 2.0 * std::sqrt(7.0) / 21.0;
      const double inner = 0.5 * std::sqrt(1.0 / 3.0 - r), outer = 0.5 * std::sqrt(1.0 / 3.0 + r);
      c_.resize(6);
      c_ << 0.0, 0.5 - outer, 0.5 - inner, 0.5 + inner, 0.5 + outer, 1.0;
      break;
    }
    default: throw std::invalid_argument("LobattoTableau: 3 to 6 stages");
  }
  const int s = stages;
  Eigen::MatrixXd V(s, s);  // V(j, m) = c_j^m
  for (int j = 0; j < s; ++j)
    for (int m = 0; m < s; ++m) V(j, m) = std::pow(c_(j), m);
  coefficients_ = V.inverse();  // column l: the monomial coefficients of ℓ_l
  a_.resize(s, s);
  for (int j = 0; j < s; ++j) a_.row(j) = integrated_basis(c_(j)).transpose();
}

Eigen::VectorXd LobattoTableau::basis(double theta) const {
  const int s = stages();
  Eigen::VectorXd powers(s);
  for (int m = 0; m < s; ++m) powers(m) = std::pow(theta, m);
  return coefficients_.transpose() * powers;
}

Eigen::VectorXd LobattoTableau::integrated_basis(double theta) const {
  const int s = stages();
  Eigen::VectorXd powers(s);
  for (int m = 0; m < s; ++m) powers(m) = std::pow(theta, m + 1) / (m + 1);
  return coefficients_.transpose() * powers;
}

}  // namespace libopt::collocation
