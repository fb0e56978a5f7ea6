// The phase adapter evaluates derivatives in the smallest of the fixed-size
// AD types compiled for the phase (1, 2, 8 slots, and 16 or 24 where the
// phase declares kMaxAdVariables) that holds the variables, and in the
// dynamically sized types above; values of phases beyond Vec<double>'s
// inline capacity go through the dynamic type too. Every path must give the
// same derivatives (against finite differences, against each other in the
// controls' block, and against the same function on a larger size class).
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/event.h"
#include "libopt/phase.h"

using namespace libopt;

namespace {

// n states, m controls, nonlinear couplings between all of them and t.
struct CoupledChain {
  int n = 1, m = 1;
  int num_states() const { return n; }
  int num_controls() const { return m; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    for (int i = 0; i < n; ++i) {
      const T& next = x((i + 1) % n);
      dx(i) = sin(x(i)) * next + u(i % m) * u(i % m) * exp(0.1 * t) + cos(u((i + 1) % m) * x(i));
    }
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    T L = 0.5 * t * t;
    for (int i = 0; i < m; ++i) L += u(i) * u(i) * x(0);
    return L;
  }
};

// The same chain with a larger fixed-size class compiled for it.
template <int Large>
struct DeclaredChain : CoupledChain {
  static constexpr int kMaxAdVariables = Large;
};

template <class Chain>
void check_every_path() {
  for (int m : {1, 2}) {
    // n + m + 1 variables: the 8-slot and the declared class, both sides
    // of each switch, and the dynamic fallback, up to beyond Vec<double>'s
    // inline capacity (33 states: values through the fallback too).
    for (int n : {1, 4, 7, 9, 12, 13, 14, 20, 21, 22, 30, 33}) {
      CAPTURE(n, m);
      Chain chain;
      chain.n = n;
      chain.m = m;
      const auto phase = make_phase(chain);
      Eigen::VectorXd x(n), u(m), none(0);
      for (int i = 0; i < n; ++i) x(i) = 0.3 + 0.1 * i;
      for (int i = 0; i < m; ++i) u(i) = -0.4 + 0.25 * i;
      PhaseWeights w;
      w.running_cost = 0.7;
      w.dynamics = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
      const DerivativeCheck c = check_phase_derivatives(*phase, 0.2, x, u, none, w);
      INFO(c.worst);
      CHECK(c.entries > 0);
      CHECK(c.max_error < 1e-6);

      // The control solve's evaluation (controls only) against the
      // controls' block of the full one.
      PhaseEvaluation all, controls;
      phase->evaluate(0.2, x, u, none, DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &all);
      phase->evaluate(0.2, x, u, none, DerivativeOrder::kSecond, PhaseVariables::kControls, &w,
                      &controls);
      REQUIRE(controls.hessian.rows() == m);
      CHECK((controls.hessian - all.hessian.block(n, n, m, m)).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((controls.df - all.df.middleCols(n, m)).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

}  // namespace

TEST_CASE("phase derivatives agree on every AD path (each fixed size and the dynamic fallback)") {
  SECTION("8-slot class and the dynamic fallback") { check_every_path<CoupledChain>(); }
  SECTION("a declared 16-slot class") { check_every_path<DeclaredChain<16>>(); }
  SECTION("a declared 24-slot class") { check_every_path<DeclaredChain<24>>(); }
}

// Derivatives of one function must not depend on the AD type: the same
// chain evaluated with a parameter that widens the variable count (into
// the next size class) gives the same blocks for x, u and t.
struct ChainWithParameters {
  static constexpr int kMaxAdVariables = 24;
  CoupledChain chain;
  int num_states() const { return chain.n; }
  int num_controls() const { return chain.m; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& dx) const {
    chain.dynamics(t, x, u, p, dx);
    for (Eigen::Index j = 0; j < p.size(); ++j) dx(0) += 0.0 * p(j);
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p) const {
    return chain.running_cost(t, x, u, p);
  }
};

TEST_CASE("the AD size classes give identical blocks for the same function") {
  // Declared 24: 6 (8-slot) → 14 with 8 parameters (24-slot); 14 → 22
  // (24-slot); 22 → 30 (dynamic).
  for (int n : {4, 12, 20}) {
    CAPTURE(n);
    const auto phase = make_phase(ChainWithParameters{CoupledChain{n, 1}});
    Eigen::VectorXd x(n), u(1), none(0), p = Eigen::VectorXd::Constant(8, 0.5);
    for (int i = 0; i < n; ++i) x(i) = 0.3 + 0.1 * i;
    u(0) = -0.4;
    PhaseWeights w;
    w.running_cost = 0.7;
    w.dynamics = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    PhaseEvaluation small, large;
    phase->evaluate(0.2, x, u, none, DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &small);
    phase->evaluate(0.2, x, u, p, DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &large);
    const int k = n + 2;  // x, u, t
    REQUIRE(large.hessian.rows() == k + 8);
    CHECK((small.f - large.f).cwiseAbs().maxCoeff() == 0.0);
    CHECK((small.df - large.df.leftCols(k)).cwiseAbs().maxCoeff() < 1e-14);
    CHECK((small.dL - large.dL.head(k)).cwiseAbs().maxCoeff() < 1e-14);
    CHECK((small.hessian - large.hessian.topLeftCorner(k, k)).cwiseAbs().maxCoeff() < 1e-13);
    CHECK(large.hessian.rightCols(8).cwiseAbs().maxCoeff() == 0.0);
    // First order agrees with the second-order evaluation's gradients.
    PhaseEvaluation first;
    phase->evaluate(0.2, x, u, p, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &first);
    CHECK((first.df - large.df).cwiseAbs().maxCoeff() < 1e-14);
  }
}

namespace {

// Links x⁻ to x⁺ nonlinearly, with a cost: 1 + 2n variables.
struct CoupledLink {
  int n = 1;
  int num_constraints() const { return n; }
  template <class T>
  void constraints(const T& t, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < n; ++i) psi(i) = xp(i) - sin(xm(i)) * xm((i + 1) % n) - t * xp((i + 2) % n);
  }
  template <class T>
  T cost(const T& t, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&) const {
    T c = t * t;
    for (int i = 0; i < n; ++i) c += exp(0.1 * xm(i)) * xp(i);
    return c;
  }
};

}  // namespace

TEST_CASE("event derivatives agree on every AD path") {
  for (int n : {1, 3, 7, 11, 13, 17}) {  // 3 .. 35 variables: every class and the fallback
    CAPTURE(n);
    const auto event = make_event(CoupledLink{n});
    Eigen::VectorXd xm(n), xp(n), none(0);
    for (int i = 0; i < n; ++i) {
      xm(i) = 0.2 + 0.05 * i;
      xp(i) = -0.1 + 0.07 * i;
    }
    const DerivativeCheck c =
        check_event_derivatives(*event, 0.4, xm, xp, none, 0.8, Eigen::VectorXd::LinSpaced(n, -1, 1));
    INFO(c.worst);
    CHECK(c.entries > 0);
    CHECK(c.max_error < 1e-6);
  }
}

namespace {

// ẋ = √x: finite at x = 0, its derivatives 1/(2√x) and −1/(4x^{3/2}) are not.
struct SquareRootGrowth {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::sqrt;
    dx(0) = sqrt(x(0)) + u(0);
  }
};

}  // namespace

// PhaseEvaluation::finite must see a non-finite entry wherever it is: in a
// derivative only (at x = 0), in the value (x < 0: NaN), and nowhere at x > 0.
// One object serves every call, as solvers reuse theirs: a first-order
// evaluation at x = 4 after a second-order one at x = −1 must not count the
// Hessian left from it (it did until 2026-12-25).
TEST_CASE("an evaluation is flagged non-finite where any value or derivative is") {
  const auto phase = make_phase(SquareRootGrowth{});
  Eigen::VectorXd x(1), u = Eigen::VectorXd::Constant(1, 0.5), none(0);
  PhaseWeights w;
  w.dynamics = Eigen::VectorXd::Ones(1);
  PhaseEvaluation e;
  for (const double x0 : {0.0, -1.0, 4.0}) {
    CAPTURE(x0);
    x(0) = x0;
    for (const DerivativeOrder order : {DerivativeOrder::kValue, DerivativeOrder::kFirst, DerivativeOrder::kSecond}) {
      phase->evaluate(0.0, x, u, none, order, PhaseVariables::kAll, &w, &e);
      const bool expected = x0 > 0.0 || (x0 == 0.0 && order == DerivativeOrder::kValue);
      CHECK(e.finite == expected);
    }
  }
}
