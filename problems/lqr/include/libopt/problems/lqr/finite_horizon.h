#pragma once
// The finite-horizon LQ problem as an ordinary optimal-control problem
// through the generic layer:
//   minimise ∫₀ᵀ ½(xᵀQx + uᵀRu) dt,  x' = Ax + Bu,  x(0) = x0,  x(T) free.
// The layer generates H = ½(xᵀQx + uᵀRu) + λᵀ(Ax + Bu), u = −R⁻¹Bᵀλ and
// λ(T) = 0; over a long horizon λ(0) → S x0 with S the stabilising CARE
// solution — a cross-check of the indirect layer against the Riccati solver.
#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/ocp.h"

namespace libopt::lqr {

struct LinearQuadraticPhase {
  Eigen::MatrixXd A, B, Q, R;
  int num_states() const { return static_cast<int>(A.rows()); }
  int num_controls() const { return static_cast<int>(B.cols()); }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    for (int i = 0; i < num_states(); ++i) {
      dx(i) = 0.0 * x(0);
      for (int j = 0; j < num_states(); ++j) dx(i) += A(i, j) * x(j);
      for (int j = 0; j < num_controls(); ++j) dx(i) += B(i, j) * u(j);
    }
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    T c = 0.0 * x(0);
    for (int i = 0; i < num_states(); ++i)
      for (int j = 0; j < num_states(); ++j) c += 0.5 * Q(i, j) * x(i) * x(j);
    for (int i = 0; i < num_controls(); ++i)
      for (int j = 0; j < num_controls(); ++j) c += 0.5 * R(i, j) * u(i) * u(j);
    return c;
  }
};

// Throws std::invalid_argument on inconsistent sizes, a non-positive
// horizon or non-finite data.
OcpProblem make_finite_horizon_problem(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                       const Eigen::VectorXd& x0, double horizon);

}  // namespace libopt::lqr
