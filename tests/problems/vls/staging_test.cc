// Free staging (AscentOptions::free_staging): the propellant masses of the
// stages before the last as free parameters of the VLS statement.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/problems/vls/vehicle.h"

using namespace libopt;
using namespace libopt::vls;

namespace {

AscentOptions staging() {
  AscentOptions o;
  o.free_staging = true;
  return o;
}

}  // namespace

TEST_CASE("free staging of vls-4stage: parameters, nominal design, nominal statement reproduced") {
  const Configuration c = named_configuration("vls-4stage");
  const OcpProblem free = make_problem(c, staging());
  const OcpProblem nominal = make_problem(c);
  REQUIRE(free.free_parameters() == std::vector<int>{1, 2, 3});
  CHECK(free.parameter_name(1) == "p1_kg");
  CHECK(free.parameter(1).value == 28888.0);
  CHECK(free.parameter(1).lower == Approx(0.6 * 28888.0));
  CHECK(free.parameter(3).upper == Approx(1.4 * 4452.0));
  CHECK(free.parameter(2).scale == 7184.0);
  const StagingDesign d = staging_design(c, {28888.0, 7184.0, 4452.0});
  REQUIRE(d.propellant_kg.size() == 4);
  CHECK(d.propellant_kg[3] == Approx(835.0).epsilon(1e-12));  // 50591 − 427 − Σ(1 + ε_i) p_i
  CHECK(d.structure_kg[0] == Approx(5922.0).epsilon(1e-12));
  CHECK(d.structure_kg[2] == Approx(1219.0).epsilon(1e-12));
  // At the nominal propellant the functions are the nominal statement's.
  REQUIRE(free.num_phases() == nominal.num_phases());
  Eigen::VectorXd x(5);
  x << 6.5e6, 0.02, 900.0, 3000.0, 20000.0;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.3);
  for (int k = 0; k < free.num_phases(); ++k) {
    PhaseEvaluation a, b;
    const Eigen::VectorXd uk = u.head(free.num_controls(k));
    free.phase(k).evaluate(50.0, x, uk, free.parameters(), DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &a);
    nominal.phase(k).evaluate(50.0, x, uk, nominal.parameters(), DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &b);
    INFO("phase " << k);
    CHECK((a.f - b.f).norm() <= 1e-9 * b.f.norm());
  }
  for (int e = 0; e < free.num_events(); ++e) {
    const int nm = e > 0 ? 5 : 0, np = e < free.num_phases() ? 5 : 0;
    EventEvaluation a, b;
    free.event(e).evaluate(100.0, x.head(nm), 0.9 * x.head(np), free.parameters(), DerivativeOrder::kValue, 1.0,
                           nullptr, &a);
    nominal.event(e).evaluate(100.0, x.head(nm), 0.9 * x.head(np), nominal.parameters(), DerivativeOrder::kValue,
                              1.0, nullptr, &b);
    INFO("event " << e);
    CHECK((a.psi - b.psi).norm() <= 1e-9 * (1.0 + b.psi.norm()));
  }
  // The last stage keeps the lift-off mass's remainder above the dry mass.
  CHECK(free.phase_options(free.num_phases() - 1).state_lower(4) == 427.0);
}

TEST_CASE("free staging: the generated MPBVP's Jacobians (with the propellant columns) match finite differences") {
  const Configuration c = named_configuration("vls-4stage");
  const OcpProblem ocp = make_problem(c, staging());
  const IndirectMpbvp bvp(ocp);
  REQUIRE(bvp.num_free_parameters() == 3);
  std::vector<PhaseGuess> guesses;
  for (const StateGuess& s : initial_state_guess(c, ocp, 7)) {
    PhaseGuess g;
    g.tau = s.tau;
    g.x = s.x;
    g.lambda = (Eigen::VectorXd(5) << -1.0, 0.0, -1.0, -1.0, 0.01).finished();
    guesses.push_back(g);
  }
  MpbvpSolution at = bvp.make_guess(guesses);
  for (Eigen::Index i = 0; i < at.parameters.size(); ++i)
    if (at.parameters(i) == 0.0) at.parameters(i) = 0.1 * std::sin(1.0 + i);
  at.parameters.tail(3) << 1.05, 0.97, 1.1;  // p̃ = p / nominal
  for (auto& ph : at.phases) ph.y.middleRows(5, 3).setConstant(0.05);  // λ̃_p
  const DerivativeCheck check = check_mpbvp_derivatives(bvp, at, 3);
  INFO(check.worst);
  CHECK(check.entries > 1000);
  CHECK(check.max_error < 1e-6);
}
