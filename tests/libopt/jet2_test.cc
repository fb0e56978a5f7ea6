// Jet2 against an independent derivative: Eigen's first-order
// AutoDiffScalar for the value and the gradient (to rounding), and central
// differences of that gradient for the Hessian. Every operator and function
// is checked on points away from their singularities, and a few against
// closed forms.
//
// The lambdas name their return type: Eigen's AutoDiffScalar operators
// return expressions that refer to their operands, which must not outlive
// the lambda's parameters.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <unsupported/Eigen/AutoDiff>

#include "libopt/autodiff.h"
#include "libopt/jet2.h"

using namespace libopt;

namespace {

constexpr int kN = 3;
using J = Jet2<kN>;
using A1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, kN, 1>>;

A1 first_order_variable(double v, int index) { return A1(v, Eigen::Matrix<double, kN, 1>::Unit(index)); }

// The first-order gradient of f at x.
template <class F>
Eigen::Vector3d gradient(F f, const Eigen::Vector3d& x, double* value = nullptr) {
  const A1 r = f(first_order_variable(x(0), 0), first_order_variable(x(1), 1), first_order_variable(x(2), 2));
  if (value) *value = r.value();
  return r.derivatives();
}

template <class F>
void compare(F f, double x0 = 0.7, double x1 = -0.4, double x2 = 1.3) {
  const Eigen::Vector3d x(x0, x1, x2);
  const J r = f(J::variable(x0, 0), J::variable(x1, 1), J::variable(x2, 2));
  double value = 0.0;
  const Eigen::Vector3d g = gradient(f, x, &value);
  CHECK(r.value() == Approx(value).epsilon(1e-15).margin(1e-15));
  for (int j = 0; j < kN; ++j) {
    CAPTURE(j);
    CHECK(r.gradient(j) == Approx(g(j)).epsilon(1e-14).margin(1e-14));
    // Column j of the Hessian: central differences of the gradient (error
    // O(h²) ≈ 1e-10, rounding ≈ 1e-11).
    const double h = 1e-5;
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    const Eigen::Vector3d column = (gradient(f, x + h * e) - gradient(f, x - h * e)) / (2.0 * h);
    for (int i = 0; i < kN; ++i) {
      CAPTURE(i);
      CHECK(r.hessian(i, j) == Approx(column(i)).epsilon(1e-8).margin(1e-8));
      CHECK(r.hessian(i, j) == r.hessian(j, i));
    }
  }
}

}  // namespace

TEST_CASE("Jet2 arithmetic against first-order AD and differences", "[jet2]") {
  compare([](auto a, auto b, auto c) -> decltype(a) { return a * b * c + a - b; });
  compare([](auto a, auto b, auto c) -> decltype(a) { return a / b + 2.0 / c - b / 3.0 + 1.5; });
  compare([](auto a, auto b, auto c) -> decltype(a) { return -a * (2.0 - b) * (c + 1.0) * 0.5; });
  compare([](auto a, auto b, auto c) -> decltype(a) {
    auto s = a;
    s += b;
    s -= 2.0 * c;
    s *= a;
    s /= c;
    s += 1.0;
    s -= 0.5;
    s *= 3.0;
    s /= 4.0;
    return s;
  });
}

TEST_CASE("Jet2 elementary functions against first-order AD and differences", "[jet2]") {
  using std::acos, std::asin, std::atan, std::atan2, std::cos, std::cosh, std::exp, std::log, std::pow, std::sin,
      std::sinh, std::sqrt, std::tan, std::tanh, std::abs;
  compare([](auto a, auto b, auto c) -> decltype(a) { return sqrt(a * a + b * b + c); });
  compare([](auto a, auto b, auto c) -> decltype(a) { return exp(a * b) + log(c) * sin(b); });
  compare([](auto a, auto b, auto c) -> decltype(a) { return cos(a - c) * tan(b); });
  compare([](auto a, auto b, auto c) -> decltype(a) {
    // Eigen's AutoDiffScalar has no atan: there atan2(·, 1) stands in.
    const decltype(a) ac = a * c;
    if constexpr (std::is_same_v<decltype(a), J>) return asin(0.5 * a) + acos(b * c / 2.0) + atan(ac);
    else return asin(0.5 * a) + acos(b * c / 2.0) + atan2(ac, decltype(a)(1.0));
  });
  compare([](auto a, auto b, auto c) -> decltype(a) { return sinh(a) * cosh(b) + tanh(c * a); });
  compare([](auto a, auto b, auto c) -> decltype(a) { return atan2(a + c, b) + atan2(b, c - 3.0); });
  compare([](auto a, auto, auto c) -> decltype(a) { return pow(c, 2.5) * pow(a, 3.0); });
  // A composite of the kind a rocket's dynamics has.
  compare([](auto a, auto b, auto c) -> decltype(a) {
    using T = decltype(a);
    const T rho = 1.2 * exp(-(c - 1.0) / 0.3);
    const T q = 0.5 * rho * (a * a + b * b);
    return (20.0 * cos(b) - q * 0.4) / (2.0 + c) - 9.8 * sin(atan2(b, a));
  });
}

TEST_CASE("Jet2 closed forms, mixed functions and comparisons", "[jet2]") {
  using std::atan2, std::cbrt, std::hypot, std::log10, std::pow;
  const J x = J::variable(2.0, 0), y = J::variable(-1.0, 1);
  // pow(2, x): d = 2^x ln 2, d² = 2^x ln² 2.
  const J p = pow(2.0, x);
  CHECK(p.value() == Approx(4.0));
  CHECK(p.gradient(0) == Approx(4.0 * std::log(2.0)));
  CHECK(p.hessian(0, 0) == Approx(4.0 * std::log(2.0) * std::log(2.0)));
  CHECK(p.hessian(0, 1) == 0.0);
  // cbrt at 8: 1/12 and −1/144.
  const J c = cbrt(J::variable(8.0, 2));
  CHECK(c.value() == Approx(2.0));
  CHECK(c.gradient(2) == Approx(1.0 / 12.0));
  CHECK(c.hessian(2, 2) == Approx(-1.0 / 144.0));
  // log10(x) = ln x / ln 10.
  CHECK(log10(x).gradient(0) == Approx(1.0 / (2.0 * std::log(10.0))));
  // hypot(x, y): ∂/∂x = x/r, ∂²/∂x∂y = −xy/r³.
  const J h = hypot(x, y);
  const double r = std::sqrt(5.0);
  CHECK(h.value() == Approx(r));
  CHECK(h.gradient(0) == Approx(2.0 / r));
  CHECK(h.hessian(0, 1) == Approx(2.0 / (r * r * r)));
  CHECK(h.hessian(1, 0) == h.hessian(0, 1));
  // pow(a, b) against exp(b log a); |·| against the sign's branch.
  const J a = J::variable(1.3, 0), b = J::variable(0.7, 1);
  const J p1 = pow(a, b * y), p2 = exp(b * y * log(a));
  const J m1 = abs(y) * a + abs(a), m2 = -y * a + a;
  for (int i = 0; i < 2; ++i) {
    CHECK(p1.gradient(i) == Approx(p2.gradient(i)).epsilon(1e-14));
    CHECK(m1.gradient(i) == m2.gradient(i));
    for (int j = 0; j < 2; ++j) {
      CHECK(p1.hessian(i, j) == Approx(p2.hessian(i, j)).epsilon(1e-13));
      CHECK(m1.hessian(i, j) == m2.hessian(i, j));
    }
  }
  // x^1.5 at 0: value and first derivative exactly 0 (not 0 · ∞).
  const J z = pow(J::variable(0.0, 0), 1.5);
  CHECK(z.value() == 0.0);
  CHECK(z.gradient(0) == 0.0);
  // atan2 with a double on either side.
  CHECK(atan2(y, 1.0).gradient(1) == Approx(0.5));
  CHECK(atan2(1.0, x).gradient(0) == Approx(-0.2));
  // Comparisons act on the value; constants carry no derivatives.
  CHECK(x > y);
  CHECK(x >= 2.0);
  CHECK(1.0 < x);
  CHECK(y != x);
  CHECK(x == 2.0);
  const J k = 3.0;
  CHECK(k.gradient(0) == 0.0);
  CHECK(k.hessian(1, 2) == 0.0);
  CHECK(J::variable(1.0, -1).gradient(0) == 0.0);
}

TEST_CASE("Eigen matrices of Jet2: norms, dot products and products with doubles", "[jet2]") {
  Eigen::Matrix<J, 3, 1> v;
  v << J::variable(1.0, 0), J::variable(2.0, 1), J::variable(2.0, 2);
  const J n = v.norm();  // |v| = 3, ∂/∂v_i = v_i/3, ∂²/∂v_0² = (9 − 1)/27
  CHECK(n.value() == Approx(3.0));
  CHECK(n.gradient(1) == Approx(2.0 / 3.0));
  CHECK(n.hessian(0, 0) == Approx(8.0 / 27.0));
  CHECK(n.hessian(0, 1) == Approx(-2.0 / 27.0));
  const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() * 2.0;
  const Eigen::Matrix<J, 3, 1> w = m.cast<J>() * v;
  CHECK(w.dot(v).value() == Approx(18.0));
  CHECK(w.dot(v).hessian(2, 2) == Approx(4.0));
  const Eigen::Matrix<J, 3, 1> s = v * 0.5;
  CHECK(s(2).gradient(2) == Approx(0.5));
}

// univariate(a, f): f run in a one-variable Jet2 and composed with a once
// must give what f gives run in a's own type, for an inner expression of
// several variables (the value exactly; derivatives to rounding).
TEST_CASE("univariate composes a function of one argument in every scalar type", "[jet2]") {
  // Each returns its argument's type (see the top of this file).
  const auto f = [](const auto& s) -> std::decay_t<decltype(s)> {
    using std::exp;
    using std::sin;
    return exp(-0.3 * s) * sin(s) + s * s * s / (1.0 + s * s);
  };
  const auto inner = [](const auto& x, const auto& y, const auto& z) -> std::decay_t<decltype(x)> {
    return x * y + z / (2.0 + x);
  };
  const double x0 = 0.7, x1 = -0.4, x2 = 1.3;
  // Jet2: against f evaluated in Jet2<3> itself.
  const J a = inner(J::variable(x0, 0), J::variable(x1, 1), J::variable(x2, 2));
  const J direct = f(a), composed = univariate(a, f);
  CHECK(composed.value() == direct.value());
  for (int i = 0; i < kN; ++i) {
    CHECK(composed.gradient(i) == Approx(direct.gradient(i)).epsilon(1e-14).margin(1e-15));
    for (int j = 0; j < kN; ++j)
      CHECK(composed.hessian(i, j) == Approx(direct.hessian(i, j)).epsilon(1e-13).margin(1e-14));
  }
  // First-order AD, fixed and dynamic size.
  const A1 b = inner(first_order_variable(x0, 0), first_order_variable(x1, 1), first_order_variable(x2, 2));
  const A1 b_direct = f(b), b_composed = univariate(b, f);
  CHECK(b_composed.value() == b_direct.value());
  for (int i = 0; i < kN; ++i) CHECK(b_composed.derivatives()(i) == Approx(b_direct.derivatives()(i)).epsilon(1e-14));
  const AdDyn1 d(b.value(), Eigen::VectorXd(b.derivatives()));
  const AdDyn1 d_composed = univariate(d, f);
  REQUIRE(d_composed.derivatives().size() == kN);
  for (int i = 0; i < kN; ++i) CHECK(d_composed.derivatives()(i) == b_composed.derivatives()(i));
  // double: f itself.
  CHECK(univariate(0.9, f) == f(0.9));
  // Two results at once.
  J r1, r2;
  univariate(a, [&](const auto& s, auto& u, auto& v) { u = f(s); v = s * s; }, r1, r2);
  CHECK(r1.value() == composed.value());
  CHECK(r1.hessian(0, 2) == composed.hessian(0, 2));
  CHECK(r2.hessian(1, 1) == Approx((a * a).hessian(1, 1)).epsilon(1e-14));
  double q1 = 0.0, q2 = 0.0;
  univariate(0.9, [&](const auto& s, auto& u, auto& v) { u = f(s); v = s * s; }, q1, q2);
  CHECK(q1 == f(0.9));
  CHECK(q2 == 0.81);
}
