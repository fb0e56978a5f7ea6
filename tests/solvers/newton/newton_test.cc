// Damped Newton on small systems: quadratic convergence, the simplified-
// correction convergence test, and clear statuses for bad input.
#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "libopt/solvers/newton.h"

using namespace libopt;

namespace {

// F_i(z) = g_i(z_i) + k z_{i−1} (no coupling in F_0): a chain whose
// Jacobian is lower bidiagonal, g_i and its derivative given.
class Chain final : public NewtonSystem {
 public:
  using Term = std::function<double(int, double)>;
  Chain(int n, Term g, Term dg, double k) : n_(n), g_(std::move(g)), dg_(std::move(dg)), k_(k) {}
  int size() const override { return n_; }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string*) override {
    F.resize(n_);
    for (int i = 0; i < n_; ++i) F(i) = g_(i, z(i)) + (i > 0 ? k_ * z(i - 1) : 0.0);
    ++residuals;
    return true;
  }
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F, Eigen::SparseMatrix<double>& J,
                std::string* e) override {
    residual(z, F, e);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n_; ++i) {
      t.emplace_back(i, i, dg_(i, z(i)));
      if (i > 0) t.emplace_back(i, i - 1, k_);
    }
    J.resize(n_, n_);
    J.setFromTriplets(t.begin(), t.end());
    return true;
  }
  int residuals = 0;

 private:
  int n_;
  Term g_, dg_;
  double k_;
};

// F_i(z) = z_i³ + z_i − c_i − 0.1 z_{i−1}, c from 1 to 3: coupled, mildly
// nonlinear.
Chain cubic_chain(int n) {
  const Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(n, 1.0, 3.0);
  return Chain(
      n, [c](int i, double z) { return z * z * z + z - c(i); }, [](int, double z) { return 3.0 * z * z + 1.0; },
      -0.1);
}

// F_i(z) = atan(z_i − a_i) + 0.05 (z_i − z_{i−1}), a from 0 to 1: from
// z = 10 the full Newton step overshoots to about −150 (atan's slope is
// 1/101 there), so the iteration must be damped far from the root and
// take full steps near it.
Chain arctangent_chain(int n) {
  const Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  return Chain(
      n, [a](int i, double z) { return std::atan(z - a(i)) + (i > 0 ? 0.05 * z : 0.0); },
      [a](int i, double z) { return 1.0 / (1.0 + (z - a(i)) * (z - a(i))) + (i > 0 ? 0.05 : 0.0); }, -0.05);
}

}  // namespace

TEST_CASE("newton: converges to the root with both linear solvers") {
  for (SparseLuBackend backend : {SparseLuBackend::kUmfpack, SparseLuBackend::kKlu}) {
    Chain chain = cubic_chain(20);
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
  Chain chain = cubic_chain(4);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(3);
  CHECK(solve_newton(chain, z, {}).status == Status::kInvalidInput);
  z = Eigen::VectorXd::Constant(4, NAN);
  CHECK(solve_newton(chain, z, {}).status == Status::kNanDetected);
}

TEST_CASE("newton: without the final residual the same root costs one evaluation less") {
  Chain with = cubic_chain(20), without = cubic_chain(20);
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

TEST_CASE("newton: a step that overshoots far is damped, and full steps resume near the root") {
  Chain system = arctangent_chain(10);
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

TEST_CASE("newton: a system that declares local blocks without a block Jacobian is told so") {
  // F(z) = z − 1 with its first unknown declared local: Newton condenses
  // such systems from their block Jacobian, which this one does not give.
  class Declared final : public NewtonSystem {
   public:
    int size() const override { return 2; }
    bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string*) override {
      F = z - Eigen::VectorXd::Ones(2);
      return true;
    }
    bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F, Eigen::SparseMatrix<double>& J,
                  std::string* e) override {
      J.resize(2, 2);
      J.setIdentity();
      return residual(z, F, e);
    }
    std::vector<LocalBlock> local_blocks() const override { return {{0, 0, 1}}; }
  } system;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
  const NewtonSummary s = solve_newton(system, z, {});
  CHECK(s.status == Status::kEvaluationFailure);
  CHECK(s.message.find("no block Jacobian") != std::string::npos);
}
