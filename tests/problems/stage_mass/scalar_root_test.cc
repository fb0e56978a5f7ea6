#include "libopt/problems/stage_mass/scalar_root.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using namespace libopt::stage_mass;

TEST_CASE("Brent's method converges to machine precision on a bracket") {
  const RootResult r = brent_root([](double x) { return std::cos(x) - x; }, 0.0, 1.0);
  REQUIRE(r.converged);
  CHECK(r.x == Approx(0.7390851332151607).epsilon(1e-15));
  CHECK(r.evaluations < 15);
  // A steep, nearly flat-then-steep function still converges.
  const RootResult s = brent_root([](double x) { return std::pow(x, 9) - 1e-9; }, 0.0, 1.0);
  REQUIRE(s.converged);
  CHECK(s.x == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("no sign change or a NaN is not converged") {
  CHECK_FALSE(brent_root([](double x) { return x * x + 1; }, -1.0, 1.0).converged);
  CHECK_FALSE(brent_root([](double) { return std::numeric_limits<double>::quiet_NaN(); }, 0.0, 1.0).converged);
}

TEST_CASE("bracketing a decreasing function from a far start") {
  const RootResult r = bracket_decreasing_root([](double x) { return 3.0 - x; }, -10.0, 0.5, -100, 100);
  REQUIRE(r.converged);
  CHECK(r.x == Approx(3.0).epsilon(1e-15));
  const RootResult l = bracket_decreasing_root([](double x) { return 3.0 - x; }, 50.0, 0.5, -100, 100);
  REQUIRE(l.converged);
  CHECK(l.x == Approx(3.0).epsilon(1e-15));
  CHECK_FALSE(bracket_decreasing_root([](double x) { return 300.0 - x; }, 0.0, 1.0, -100, 100).converged);
}
