// libopt::solve with a free static parameter on both paths: the drift
// problem x' = u + p, x(0) = 0, x(1) = 1, min ½∫u² dt + ½p² (p* = ½, J* = ¼).
#include <catch2/catch.hpp>

#include <cmath>

#include "free_parameter_problems.h"
#include "libopt/parameter_analysis.h"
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

  // kAuto: the direct solution holds p at the bound, the handoff keeps it
  // there (the indirect statement with p fixed at 0.3) and verification
  // checks the sign of dJ/dp = 2p − 1 = −0.4 (J falls with p: the upper
  // bound is truly active).
  const SolveResult a = solve_with(bounded, SolveMethod::kAuto);
  INFO(a.full_report());
  REQUIRE(a.verified);
  CHECK(a.method == "collocation");
  CHECK(a.held_parameters == std::vector<int>{0});
  CHECK(a.message.find("p held at its upper bound 0.3") != std::string::npos);
  CHECK(std::abs(a.free_parameters(0) - 0.3) < 1e-12);
  CHECK(std::abs(a.objective - 0.29) < 1e-8);
  Eigen::VectorXd dJ;
  REQUIRE(parameter_gradient(bounded, a.trajectory, &dJ));
  CHECK(std::abs(dJ(0) + 0.4) < 1e-8);

  // Collocation from a guess at the bound holds it too.
  const Guess at_bound = to_guess(bounded, d);
  const SolveResult g = solve(bounded, [] { SolveOptions o; o.method = SolveMethod::kCollocation; return o; }(), &at_bound);
  INFO(g.full_report());
  REQUIRE(g.verified);
  CHECK(g.held_parameters == std::vector<int>{0});
  CHECK(std::abs(g.objective - 0.29) < 1e-8);
}

TEST_CASE("free parameter at a wrongly held bound: verification says the bound is not active",
          "[solve][free_parameters]") {
  // Guess p at its lower bound −1 < p* = ½: held there, dJ/dp = 2p − 1 = −3
  // points out of the interval's inside, so the bound cannot be active.
  const OcpProblem bounded = make_drift_problem(ParameterSpec::free("p", -1.0, -1.0, 1.0, 0.5));
  SolveOptions o;
  o.method = SolveMethod::kCollocation;
  const SolveResult r = solve(bounded, o);
  INFO(r.full_report());
  CHECK_FALSE(r.verified);
  CHECK(r.held_parameters == std::vector<int>{0});
  const VerificationCheck& s = check_named(r, "parameter_stationarity");
  CHECK_FALSE(s.passed);
  CHECK(s.detail.find("at a bound") != std::string::npos);
}

TEST_CASE("perturbation check: J(p* ± δ) − J* is O(δ²), one-sided at an active bound", "[solve][free_parameters]") {
  SolveOptions o;
  o.method = SolveMethod::kDirectThenCollocation;
  {
    const OcpProblem problem = make_drift_problem();
    const SolveResult best = solve(problem, o);
    REQUIRE(best.verified);
    const PerturbationCheck c = check_parameter_perturbations(problem, best, {}, o);
    INFO(c.report());
    CHECK(c.passed);
    REQUIRE(c.parameters.size() == 1);
    CHECK(c.parameters[0].solves.size() == 4);  // ±δ at two steps
    CHECK(std::abs(c.parameters[0].observed_order - 2.0) < 1e-3);  // J quadratic in p
    // δ = 0.01 · scale 0.5: J(p* ± δ) − J* = δ² exactly.
    CHECK(std::abs(c.parameters[0].solves[0].change - 0.005 * 0.005) < 1e-10);
  }
  {
    const OcpProblem bounded = make_drift_problem(ParameterSpec::free("p", 0.0, -1.0, 0.3, 0.5));
    const SolveResult best = solve(bounded, o);
    REQUIRE(best.verified);
    Eigen::VectorXd dJ;
    REQUIRE(parameter_gradient(bounded, best.trajectory, &dJ));
    const PerturbationCheck c = check_parameter_perturbations(bounded, best, dJ, o);
    INFO(c.report());
    CHECK(c.passed);
    REQUIRE(c.parameters.size() == 1);
    CHECK(c.parameters[0].side == 1);
    CHECK(c.parameters[0].solves.size() == 2);  // only into the interval
    CHECK(c.parameters[0].solves[0].step < 0.0);
    CHECK(std::abs(c.parameters[0].observed_order - 2.0) < 1e-3);
    // A wrong multiplier leaves a first-order remainder: the check fails.
    const PerturbationCheck wrong = check_parameter_perturbations(bounded, best, Eigen::VectorXd::Zero(1), o);
    INFO(wrong.report());
    CHECK_FALSE(wrong.passed);
    CHECK(std::abs(wrong.parameters[0].observed_order - 1.0) < 0.1);
  }
}
