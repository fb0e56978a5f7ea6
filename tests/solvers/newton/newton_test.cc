// Damped Newton on small systems: quadratic convergence, the simplified-
// correction convergence test, and clear statuses for bad input.
#include <cmath>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "libopt/solvers/newton.h"

using namespace libopt;

namespace {

// F_i(z) = z_i³ + z_i − c_i − 0.1 z_{i−1}: a coupled, mildly nonlinear chain.
class Chain final : public NewtonSystem {
 public:
  explicit Chain(int n) : c_(Eigen::VectorXd::LinSpaced(n, 1.0, 3.0)) {}
  int size() const override { return static_cast<int>(c_.size()); }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string*) override {
    F.resize(size());
    for (int i = 0; i < size(); ++i)
      F(i) = z(i) * z(i) * z(i) + z(i) - c_(i) - (i > 0 ? 0.1 * z(i - 1) : 0.0);
    ++residuals;
    return true;
  }
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F, Eigen::SparseMatrix<double>& J,
                std::string* e) override {
    residual(z, F, e);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < size(); ++i) {
      t.emplace_back(i, i, 3.0 * z(i) * z(i) + 1.0);
      if (i > 0) t.emplace_back(i, i - 1, -0.1);
    }
    J.resize(size(), size());
    J.setFromTriplets(t.begin(), t.end());
    return true;
  }
  int residuals = 0;

 private:
  Eigen::VectorXd c_;
};

}  // namespace

TEST_CASE("newton: converges to the root with both linear solvers") {
  for (SparseLuBackend backend : {SparseLuBackend::kUmfpack, SparseLuBackend::kKlu}) {
    Chain chain(20);
    Eigen::VectorXd z = Eigen::VectorXd::Constant(20, 3.0);
    NewtonOptions o;
    o.linear_solver = backend;
    const NewtonSummary s = solve_newton(chain, z, o);
    INFO(s.message);
    REQUIRE(s.status == Status::kConverged);
    Eigen::VectorXd F;
    chain.residual(z, F, nullptr);
    CHECK(F.cwiseAbs().maxCoeff() < 1e-12);
    CHECK(s.residual_norm < 1e-12);
    // Plain full-step Newton, which stops when its correction is below the
    // tolerance, spends two Jacobians more: the one that only confirms
    // convergence, which the simplified-correction test saves, and the one
    // before it, which a chord step on the same factorisation replaces
    // once the iteration contracts fast.
    Eigen::VectorXd w = Eigen::VectorXd::Constant(20, 3.0);
    int plain_jacobians = 0;
    for (;;) {
      Eigen::SparseMatrix<double> J;
      chain.jacobian(w, F, J, nullptr);
      ++plain_jacobians;
      const Eigen::VectorXd dw = Eigen::MatrixXd(J).lu().solve(-F);
      w += dw;
      if ((dw.array().abs() / (1.0 + w.array().abs())).maxCoeff() <= o.tolerance) break;
    }
    CHECK(s.iterations <= 8);
    CHECK(s.jacobian_evaluations == plain_jacobians - 2);
  }
}

TEST_CASE("newton: a wrong-sized or NaN start is refused with a status") {
  Chain chain(4);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(3);
  CHECK(solve_newton(chain, z, {}).status == Status::kInvalidInput);
  z = Eigen::VectorXd::Constant(4, NAN);
  CHECK(solve_newton(chain, z, {}).status == Status::kNanDetected);
}

TEST_CASE("newton: without the final residual the same root costs one evaluation less") {
  Chain with(20), without(20);
  Eigen::VectorXd a = Eigen::VectorXd::Constant(20, 3.0), b = a;
  NewtonOptions o;
  const NewtonSummary sa = solve_newton(with, a, o);
  o.final_residual = false;
  const NewtonSummary sb = solve_newton(without, b, o);
  REQUIRE(sa.status == Status::kConverged);
  REQUIRE(sb.status == Status::kConverged);
  CHECK(a == b);
  CHECK(without.residuals == with.residuals - 1);
  CHECK(sb.residual_evaluations == sa.residual_evaluations - 1);
  // The reported residual is that of the last point evaluated, one
  // quadratically convergent step before the root: small, not final.
  CHECK(sb.residual_norm >= sa.residual_norm);
  CHECK(sb.residual_norm < 1e-6);
}

namespace {

// F_i(z) = atan(z_i − a_i) + 0.05 (z_i − z_{i−1}): from z = 10 the full
// Newton step overshoots to about −150 (atan's slope is 1/101 there), so
// the iteration must be damped far from the root and take full steps near
// it.
class Arctangents final : public NewtonSystem {
 public:
  explicit Arctangents(int n) : a_(Eigen::VectorXd::LinSpaced(n, 0.0, 1.0)) {}
  int size() const override { return static_cast<int>(a_.size()); }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string*) override {
    F.resize(size());
    for (int i = 0; i < size(); ++i) F(i) = std::atan(z(i) - a_(i)) + 0.05 * (i > 0 ? z(i) - z(i - 1) : 0.0);
    return true;
  }
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F, Eigen::SparseMatrix<double>& J,
                std::string* e) override {
    residual(z, F, e);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < size(); ++i) {
      const double d = z(i) - a_(i);
      t.emplace_back(i, i, 1.0 / (1.0 + d * d) + (i > 0 ? 0.05 : 0.0));
      if (i > 0) t.emplace_back(i, i - 1, -0.05);
    }
    J.resize(size(), size());
    J.setFromTriplets(t.begin(), t.end());
    return true;
  }

 private:
  Eigen::VectorXd a_;
};

}  // namespace

TEST_CASE("newton: a step that overshoots far is damped, and full steps resume near the root") {
  Arctangents system(10);
  Eigen::VectorXd z = Eigen::VectorXd::Constant(10, 10.0);
  const NewtonSummary s = solve_newton(system, z, {});
  INFO(s.message);
  REQUIRE(s.status == Status::kConverged);
  Eigen::VectorXd F;
  system.residual(z, F, nullptr);
  CHECK(F.cwiseAbs().maxCoeff() < 1e-12);
  // Damping predicted from the last step's contraction and corrected from
  // each trial (newton.h): 5 Jacobians and 12 residuals; halving on failure
  // and doubling per iteration took 6 and 15.
  CHECK(s.iterations <= 5);
  CHECK(s.residual_evaluations <= 12);
}
