#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"

using namespace libopt;
using namespace libopt::vls;

namespace {

Eigen::VectorXd state(double r, double sigma, double u, double v, double m) {
  Eigen::VectorXd x(5);
  x << r, sigma, u, v, m;
  return x;
}

}  // namespace

TEST_CASE("atmosphere and speed of sound of the thesis") {
  CHECK(air_density(0.0) == Approx(1.225));
  CHECK(air_density(10.0) == Approx(0.41).epsilon(0.1));  // ~0.41 kg/m³ at 10 km
  CHECK(air_density(100.0) < 1e-5);
  CHECK(speed_of_sound(0.0) == Approx(340.0));
}

TEST_CASE("the thesis' aerodynamic fits follow the tables; PCHIP reproduces them exactly") {
  const FitDeviation dev = fit_deviation();
  for (int c = 0; c < 4; ++c) CHECK(dev.max_abs[c] < 0.5);
  for (int i = 0; i < kTablePoints; ++i) {
    double CA, CN;
    aero_coefficients(1, AeroModel::kPchipTables, kTableMach[i], CA, CN);
    CHECK(CA == Approx(kTableCA1[i]));
    CHECK(CN == Approx(kTableCN1[i]));
    aero_coefficients(2, AeroModel::kPchipTables, kTableMach[i], CA, CN);
    CHECK(CA == Approx(kTableCA2[i]));
    CHECK(CN == Approx(kTableCN2[i]));
  }
}

TEST_CASE("delta-v budgets of the shipped configurations (spec numbers)") {
  const DeltaVBudget nominal = delta_v_budget(named_configuration("nominal-3stage"));
  REQUIRE(nominal.per_stage_mps.size() == 3);
  CHECK(nominal.per_stage_mps[0] == Approx(2158).margin(1));
  CHECK(nominal.per_stage_mps[1] == Approx(1650).margin(1));
  CHECK(nominal.per_stage_mps[2] == Approx(2770).margin(1));
  CHECK(nominal.ideal_mps == Approx(6578).margin(2));
  CHECK(nominal.required_mps + 463.8318 == Approx(7508).margin(1));
  CHECK_FALSE(nominal.sufficient());
  const Configuration thesis = named_configuration("thesis");
  CHECK(thesis.stages[2].mass_flow_kgps == 20.0);
  CHECK(thesis.stages[2].thrust_n == Approx(206940).margin(5));
  const Configuration four = named_configuration("vls-4stage");
  REQUIRE(four.stages.size() == 4);
  double total = four.mission.reference_dry_mass_kg;
  for (const auto& s : four.stages) total += s.propellant_kg + s.dropped_mass_kg;
  CHECK(total == Approx(50591));
  CHECK(delta_v_budget(four).sufficient());
  CHECK_THROWS_WITH(named_configuration("vls-5stage"), Catch::Contains("unknown configuration"));
}

TEST_CASE("dynamics are finite and differentiable at lift-off where V_r -> 0") {
  const Configuration c = named_configuration("thesis");
  const OcpProblem ocp = make_problem(c);
  const double omega = c.environment.omega_e * std::cos(c.environment.latitude_deg * M_PI / 180.0);
  const double r0 = c.mission.initial_radius_m;
  Eigen::VectorXd u = Eigen::VectorXd::Constant(1, M_PI / 2);
  for (const double relative : {0.0, 1e-9, 0.9, 30.0}) {
    const Eigen::VectorXd x = state(r0, 0.0, 0.0, r0 * omega + relative, 50591.0);
    PhaseEvaluation e;
    PhaseWeights w;
    w.running_cost = 1.0;
    w.dynamics = Eigen::VectorXd::Constant(5, 0.3);
    ocp.phase(0).evaluate(0.0, x, u, Eigen::VectorXd(), DerivativeOrder::kSecond,
                          PhaseVariables::kAll, &w, &e);
    INFO("V_r = " << relative);
    CHECK(e.finite);
    CHECK(e.f(2) > 0);  // thrust upwards beats gravity at lift-off
  }
}

TEST_CASE("AD derivatives of every VLS phase and event match finite differences") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    for (const AeroModel model : {AeroModel::kThesisFits, AeroModel::kPchipTables}) {
      Configuration c = named_configuration(name);
      c.environment.aero_model = model;
      AscentOptions options;
      options.max_dynamic_pressure_pa = 45000.0;
      const OcpProblem ocp = make_problem(c, options);
      PhaseWeights w;
      w.running_cost = 0.7;
      w.dynamics = (Eigen::VectorXd(5) << -2e-3, 0.4, -0.9, -1.3, 2e-4).finished();
      for (int k = 0; k < ocp.num_phases(); ++k) {
        w.path_constraints = Eigen::VectorXd::Constant(ocp.phase(k).num_path_constraints(), 0.5);
        // Mid-atmosphere, transonic (M ≈ 1.3, PCHIP interior), and high up.
        for (const auto& x : {state(6.39e6, 0.01, 350.0, 720.0, 4e4), state(6.45e6, 0.05, 900.0, 2500.0, 1.5e4),
                              state(6.9e6, 0.2, 600.0, 6000.0, 5e3)}) {
          const Eigen::VectorXd u = Eigen::VectorXd::Constant(ocp.num_controls(k), 1.1);
          const DerivativeCheck check =
              check_phase_derivatives(ocp.phase(k), 50.0, x, u, Eigen::VectorXd(), w, 1e-7);
          INFO(name << " phase " << k << ": " << check.worst);
          CHECK(check.max_error < 2e-5);
        }
      }
      for (int e = 0; e <= ocp.num_phases(); ++e) {
        const Eigen::VectorXd xm = e > 0 ? state(6.5e6, 0.1, 800.0, 3000.0, 2e4) : Eigen::VectorXd();
        const Eigen::VectorXd xp = e < ocp.num_phases() ? state(6.5e6, 0.1, 800.0, 3000.0, 1.5e4) : Eigen::VectorXd();
        const Eigen::VectorXd nu = Eigen::VectorXd::LinSpaced(ocp.event(e).num_constraints(), -1, 1);
        const DerivativeCheck check = check_event_derivatives(ocp.event(e), 100.0, xm, xp, Eigen::VectorXd(), 1.0, nu);
        INFO(name << " event " << e << ": " << check.worst);
        CHECK(check.max_error < 1e-6);
      }
    }
  }
}

TEST_CASE("invalid configurations are rejected with the offending value named") {
  Configuration c = named_configuration("thesis");
  c.stages[1].thrust_n = -1.0;
  CHECK_THROWS_WITH(make_problem(c), Catch::Contains("stage 2: thrust must be positive"));
  c = named_configuration("thesis");
  c.mission.target_radius_m = 6e6;
  CHECK_THROWS_WITH(make_problem(c), Catch::Contains("target_radius_m must exceed"));
  c = named_configuration("thesis");
  c.mission.liftoff_mass_kg = 30000;
  CHECK_THROWS_WITH(make_problem(c), Catch::Contains("weigh more than the lift-off mass"));
}

TEST_CASE("the generated VLS MPBVP (costates, control solve, jump and H conditions) matches finite differences") {
  for (const std::string name : {"thesis", "vls-4stage"}) {
    const Configuration c = named_configuration(name);
    const OcpProblem ocp = make_problem(c);
    IndirectMpbvp bvp(ocp);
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
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at, 3);
    INFO(name << ": " << check.worst);
    CHECK(check.entries > 1000);
    CHECK(check.max_error < 1e-6);
  }
}

TEST_CASE("second derivatives stay finite high up, where Mach is large (stage 2)") {
  // The point at which the direct path once saw a NaN Hessian: scaled
  // x ≈ (6.458, 0.0243, 2.822, 4.274, 1.578), β ≈ 0.174.
  const Configuration c = named_configuration("thesis");
  const OcpProblem ocp = make_problem(c);
  const Eigen::VectorXd x = state(6.458e6, 0.0243, 2822.0, 4274.0, 15780.0);
  PhaseWeights w;
  w.running_cost = 1.0;
  w.dynamics = Eigen::VectorXd::Constant(5, 0.5);
  PhaseEvaluation e;
  ocp.phase(1).evaluate(100.0, x, Eigen::VectorXd::Constant(1, 0.174), Eigen::VectorXd(),
                        DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &e);
  CHECK(e.finite);
  CHECK(e.hessian.allFinite());
  const DerivativeCheck check = check_phase_derivatives(ocp.phase(1), 100.0, x,
                                                        Eigen::VectorXd::Constant(1, 0.174),
                                                        Eigen::VectorXd(), w, 1e-7);
  INFO(check.worst);
  CHECK(check.max_error < 1e-5);
}
