// solve_direct with a free static parameter: the value and its bound
// multiplier (the drift problem, tests/common/free_parameter_problems.h).
#include <cmath>

#include <catch2/catch.hpp>

#include "free_parameter_problems.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

TEST_CASE("direct: free parameter interior (p* = 1/2) and at an active bound (p = 0.3)") {
  const DirectResult free = solve_direct(testing::make_drift_problem(), nullptr);
  INFO(free.summary.full_report());
  REQUIRE(free.status == Status::kConverged);
  REQUIRE(free.free_parameters.size() == 1);
  CHECK(std::abs(free.free_parameters(0) - 0.5) < 1e-8);
  CHECK(std::abs(free.summary.objective - 0.25) < 1e-8);
  CHECK(std::abs(free.free_parameter_bound_multipliers(0)) < 1e-8);

  // p ≤ 0.3: J(p) = ½(1 − p)² + ½p², dJ/dp = 2p − 1 = −0.4 at the bound,
  // which the bound multiplier reports (∂J/∂p = −multiplier).
  const DirectResult bounded =
      solve_direct(testing::make_drift_problem(ParameterSpec::free("p", 0.0, -1.0, 0.3, 0.5)), nullptr);
  INFO(bounded.summary.full_report());
  REQUIRE(bounded.status == Status::kConverged);
  CHECK(std::abs(bounded.free_parameters(0) - 0.3) < 1e-8);
  CHECK(std::abs(bounded.summary.objective - 0.29) < 1e-8);
  CHECK(std::abs(bounded.free_parameter_bound_multipliers(0) - 0.4) < 1e-6);
}
