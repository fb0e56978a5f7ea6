#pragma once
// Small MPBVPs with known solutions or known failures, for the shooting tests.
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "libopt/mpbvp.h"

namespace shooting_test {

// Scalar y' = F(y) with one boundary condition y(0) = 0; the dynamics are
// chosen to fail in a known way from a known guess.
class ScalarProblem final : public libopt::Mpbvp {
 public:
  enum class Mode {
    kRiccati,      // F = y²: y(τ) = y_a / (1 − y_a (τ − τ_a)) blows up
    kNanLog,       // F = −1 + 0·log(y): NaN once y < 0
    kRefuseBelow,  // F = −1, but rhs() returns false once y < 0
  };
  explicit ScalarProblem(Mode mode) : mode_(mode) {}
  int num_phases() const override { return 1; }
  int dimension(int) const override { return 1; }
  int num_parameters() const override { return 0; }
  bool rhs(int, double, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::VectorXd&,
           Eigen::VectorXd& F, Eigen::MatrixXd* dF_dy, Eigen::MatrixXd* dF_dp,
           std::string* error) const override {
    F.resize(1);
    double dF = 0.0;
    switch (mode_) {
      case Mode::kRiccati:
        F(0) = y(0) * y(0);
        dF = 2.0 * y(0);
        break;
      case Mode::kNanLog:
        F(0) = -1.0 + 0.0 * std::log(y(0));
        break;
      case Mode::kRefuseBelow:
        if (y(0) < 0) {
          if (error) *error = "y must stay positive";
          return false;
        }
        F(0) = -1.0;
        break;
    }
    if (dF_dy) *dF_dy = Eigen::MatrixXd::Constant(1, 1, dF);
    if (dF_dp) dF_dp->resize(1, 0);
    return true;
  }
  bool boundary(const std::vector<Eigen::VectorXd>& ya, const std::vector<Eigen::VectorXd>&,
                const Eigen::VectorXd&, Eigen::VectorXd& g, libopt::BoundaryJacobian* J,
                std::string*) const override {
    g = ya[0];
    if (J) {
      J->d_start = {Eigen::MatrixXd::Identity(1, 1)};
      J->d_end = {Eigen::MatrixXd::Zero(1, 1)};
      J->d_parameters.resize(1, 0);
    }
    return true;
  }

 private:
  Mode mode_;
};

// Two phases of the harmonic oscillator y' = p (y₂, −y₁) (p: an unknown
// time scale), y(0) = (1, 0), continuity between the phases, y₂(1) = 0 at
// the end of phase 1 — so y = (cos 2pτ', −sin 2pτ') over both phases and the
// root near the guess p = 1.3 is p = π/2. Also a problem with ∂F/∂P ≠ 0 for
// the sensitivity checks.
class TwoPhaseOscillator final : public libopt::Mpbvp {
 public:
  int num_phases() const override { return 2; }
  int dimension(int) const override { return 2; }
  int num_parameters() const override { return 1; }
  bool rhs(int, double, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::VectorXd& P,
           Eigen::VectorXd& F, Eigen::MatrixXd* dF_dy, Eigen::MatrixXd* dF_dp,
           std::string*) const override {
    const double p = P(0);
    F.resize(2);
    F << p * y(1), -p * y(0);
    if (dF_dy) {
      dF_dy->resize(2, 2);
      *dF_dy << 0.0, p, -p, 0.0;
    }
    if (dF_dp) {
      dF_dp->resize(2, 1);
      *dF_dp << y(1), -y(0);
    }
    return true;
  }
  bool boundary(const std::vector<Eigen::VectorXd>& ya, const std::vector<Eigen::VectorXd>& yb,
                const Eigen::VectorXd&, Eigen::VectorXd& g, libopt::BoundaryJacobian* J,
                std::string*) const override {
    g.resize(5);
    g << ya[0](0) - 1.0, ya[0](1), ya[1](0) - yb[0](0), ya[1](1) - yb[0](1), yb[1](1);
    if (J) {
      J->d_start.assign(2, Eigen::MatrixXd::Zero(5, 2));
      J->d_end.assign(2, Eigen::MatrixXd::Zero(5, 2));
      J->d_parameters = Eigen::MatrixXd::Zero(5, 1);
      J->d_start[0](0, 0) = 1.0;
      J->d_start[0](1, 1) = 1.0;
      J->d_start[1](2, 0) = 1.0;
      J->d_start[1](3, 1) = 1.0;
      J->d_end[0](2, 0) = -1.0;
      J->d_end[0](3, 1) = -1.0;
      J->d_end[1](4, 1) = 1.0;
    }
    return true;
  }
};

// A nonlinear pendulum with a parameter in the dynamics, for the
// finite-difference check of ∂φ/∂P: y' = p (y₂, −sin y₁ − 0.1 p y₂).
class Pendulum final : public libopt::Mpbvp {
 public:
  int num_phases() const override { return 1; }
  int dimension(int) const override { return 2; }
  int num_parameters() const override { return 1; }
  bool rhs(int, double, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::VectorXd& P,
           Eigen::VectorXd& F, Eigen::MatrixXd* dF_dy, Eigen::MatrixXd* dF_dp,
           std::string*) const override {
    const double p = P(0);
    F.resize(2);
    F << p * y(1), p * (-std::sin(y(0)) - 0.1 * p * y(1));
    if (dF_dy) {
      dF_dy->resize(2, 2);
      *dF_dy << 0.0, p, -p * std::cos(y(0)), -0.1 * p * p;
    }
    if (dF_dp) {
      dF_dp->resize(2, 1);
      *dF_dp << y(1), -std::sin(y(0)) - 0.2 * p * y(1);
    }
    return true;
  }
  bool boundary(const std::vector<Eigen::VectorXd>& ya, const std::vector<Eigen::VectorXd>& yb,
                const Eigen::VectorXd&, Eigen::VectorXd& g, libopt::BoundaryJacobian* J,
                std::string*) const override {
    g.resize(3);
    g << ya[0](0) - 1.0, ya[0](1), yb[0](1);
    if (J) {
      J->d_start = {Eigen::MatrixXd::Zero(3, 2)};
      J->d_end = {Eigen::MatrixXd::Zero(3, 2)};
      J->d_parameters = Eigen::MatrixXd::Zero(3, 1);
      J->d_start[0](0, 0) = 1.0;
      J->d_start[0](1, 1) = 1.0;
      J->d_end[0](2, 1) = 1.0;
    }
    return true;
  }
};

}  // namespace shooting_test
