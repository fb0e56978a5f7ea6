#pragma once
// The s-stage Lobatto IIIA collocation formula on [0, 1]: the nodes c
// (0 and 1 included), the coefficients a_jl = ∫_0^{c_j} ℓ_l, and the
// collocation polynomial u(θ) = y_0 + h Σ_l b_l(θ) F_l through the stage
// slopes F_l (b_l = ∫_0^θ ℓ_l, ℓ_l the Lagrange basis on c). Order 2s − 2
// at the interval ends, u of degree s: its defect u' − f(u) is O(h^s).
#include <Eigen/Core>

namespace libopt::collocation {

class LobattoTableau {
 public:
  explicit LobattoTableau(int stages);  // 3 to 6
  int stages() const { return static_cast<int>(c_.size()); }
  const Eigen::VectorXd& nodes() const { return c_; }
  const Eigen::MatrixXd& a() const { return a_; }  // stages × stages, row 0 zero
  // ℓ_l(θ) and b_l(θ) = ∫_0^θ ℓ_l, for all l.
  Eigen::VectorXd basis(double theta) const;
  Eigen::VectorXd integrated_basis(double theta) const;

 private:
  Eigen::VectorXd c_;
  Eigen::MatrixXd coefficients_;  // ℓ_l(θ) = Σ_m coefficients_(m, l) θ^m
  Eigen::MatrixXd a_;
};

}  // namespace libopt::collocation
