// libopt::solve with a free static parameter on both paths: the drift
// problem x' = u + p, x(0) = 0, x(1) = 1, min ½∫u² dt + ½p² (p* = ½, J* = ¼).
#include <catch2/catch.hpp>

#include <cmath>

#include "free_parameter_problems.h"
#include "libopt/solve.h"

using namespace libopt;
using namespace libopt::testing;

namespace {

SolveResult solve_with(const OcpProblem& problem, SolveMethod method) {
  SolveOptions o;
  o.method = method;
  return solve(problem, o);
}

const VerificationCheck& check_named(const SolveResult& r, const std::string& name) {
  const VerificationCheck* c = r.verification.find(name);
  INFO(r.full_report());
  REQUIRE(c != nullptr);
  return *c;
}

}  // namespace

TEST_CASE("free parameter: the direct path finds p* = 1/2, J* = 1/4", "[solve][free_parameters]") {
  const SolveResult r = solve_with(make_drift_problem(), SolveMethod::kDirect);
  INFO(r.full_report());
  REQUIRE(r.verified);
  CHECK(r.method == "direct");
  REQUIRE(r.free_parameters.size() == 1);
  CHECK(std::abs(r.free_parameters(0) - 0.5) < 1e-8);
  CHECK(std::abs(r.objective - 0.25) < 1e-8);
  CHECK(r.trajectory.parameters(0) == r.free_parameters(0));
  // From the direct costate estimates (the looser threshold).
  const VerificationCheck& s = check_named(r, "parameter_stationarity");
  CHECK(s.passed);
  CHECK(s.value < 1e-6);
}

TEST_CASE("free parameter: the indirect path (handoff and collocation) finds p* = 1/2, J* = 1/4",
          "[solve][free_parameters]") {
  for (SolveMethod m : {SolveMethod::kAuto, SolveMethod::kCollocation, SolveMethod::kDirectThenShooting}) {
    const SolveResult r = solve_with(make_drift_problem(), m);
    INFO(to_string(m) << "\n" << r.full_report());
    REQUIRE(r.verified);
    CHECK(r.method != "direct");
    CHECK(std::abs(r.free_parameters(0) - 0.5) < 1e-8);
    CHECK(std::abs(r.objective - 0.25) < 1e-8);
    const VerificationCheck& s = check_named(r, "parameter_stationarity");
    CHECK(s.value < 1e-8);
    CHECK(s.threshold == 1e-6);
  }
}

TEST_CASE("free parameter: J is stationary at p* (re-solves with p fixed at p* +- delta)",
          "[solve][free_parameters]") {
  const SolveResult best = solve_with(make_drift_problem(), SolveMethod::kAuto);
  REQUIRE(best.verified);
  const double p = best.free_parameters(0), J = best.objective;
  for (double delta : {1e-2, 3e-3}) {
    double dJ[2];
    for (int side = 0; side < 2; ++side) {
      const double at = p + (side ? delta : -delta);
      const SolveResult r = solve_with(make_drift_problem(ParameterSpec::fixed("p", at)), SolveMethod::kAuto);
      INFO(r.full_report());
      REQUIRE(r.verified);
      dJ[side] = r.objective - J;
    }
    INFO("delta " << delta << ": J(p* - d) - J* = " << dJ[0] << ", J(p* + d) - J* = " << dJ[1]);
    // J(p) = ½(1 − p)² + ½p²: J(p* ± δ) − J* = c δ² with c = 1 and no first-order term.
    CHECK(std::abs(dJ[0] / (delta * delta) - 1.0) < 1e-4);
    CHECK(std::abs(dJ[1] / (delta * delta) - 1.0) < 1e-4);
  }
}

TEST_CASE("free parameter at an active bound: direct holds it, the indirect path reports it",
          "[solve][free_parameters]") {
  // p ≤ 0.3 < p*: the optimum is p = 0.3, J = ½·0.7² + ½·0.3² = 0.29.
  const OcpProblem bounded = make_drift_problem(ParameterSpec::free("p", 0.0, -1.0, 0.3, 0.5));
  const SolveResult d = solve_with(bounded, SolveMethod::kDirect);
  INFO(d.full_report());
  REQUIRE(d.verified);
  CHECK(std::abs(d.free_parameters(0) - 0.3) < 1e-8);
  CHECK(std::abs(d.objective - 0.29) < 1e-8);
  CHECK(check_named(d, "parameter_bounds").passed);
  CHECK(check_named(d, "parameter_stationarity").passed);  // the sign that holds it at the bound

  // The indirect conditions are those of an interior optimum: collocation
  // converges to p = ½, outside the bound, and verification says so.
  const SolveResult c = solve_with(bounded, SolveMethod::kCollocation);
  INFO(c.full_report());
  CHECK_FALSE(c.verified);
  const VerificationCheck& b = check_named(c, "parameter_bounds");
  CHECK_FALSE(b.passed);
  CHECK(b.detail.find("bound is active") != std::string::npos);
  CHECK(c.message.find("parameter_bounds") != std::string::npos);

  // kAuto: the indirect candidate fails verification, the direct one is returned.
  const SolveResult a = solve_with(bounded, SolveMethod::kAuto);
  INFO(a.full_report());
  REQUIRE(a.verified);
  CHECK(a.method == "direct");
  CHECK(std::abs(a.free_parameters(0) - 0.3) < 1e-8);
}
