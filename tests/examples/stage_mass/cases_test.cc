// The driver's case computations: Table 1 and the three Tewari designs,
// every method agreeing, masses per stage.
#include "cases.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "summary.h"

using namespace stage_mass_driver;
using libopt::Status;

TEST_CASE("Table 1: closed forms within 2e-6 of the print, AD within 1e-10") {
  const TradeoffReport t = run_tradeoff(table1_case());
  double worst = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    worst = std::max(worst, std::fabs(t.closed_form.dmL_dms[k] - table1_printed_dmL_dms()[k]));
    worst = std::max(worst, std::fabs(t.closed_form.dmL_dmp[k] - table1_printed_dmL_dmp()[k]));
  }
  CHECK(worst <= 2e-6);
  CHECK(t.max_autodiff_difference <= 1e-10);
  CHECK(t.delta_v_mps == Approx(13155).margin(1));
}

TEST_CASE("two-stage designs: sweep, NLopt and Lagrange agree to 1e-8") {
  struct Expected { const char* name; double l1, l2, lt; };
  const std::vector<DesignCase> designs = default_designs();
  REQUIRE(designs.size() == 3);
  const Expected expected[] = {{"tewari_8_5_beta2_1_5", 0.20373897, 0.04992768, 0.01017221},
                               {"tewari_8_5_beta2_1_75", 0.42612142, 0.04969393, 0.02117565}};
  for (int i = 0; i < 2; ++i) {
    const DesignReport d = run_design(designs[i]);
    INFO(d.design.name << ": " << d.message);
    CHECK(d.design.name == expected[i].name);
    REQUIRE(d.status == Status::kConverged);
    CHECK(d.max_lambda_difference <= 1e-8);
    for (const auto* s : {&d.sweep.solution, &d.nlopt.solution, &d.lagrange.solution}) {
      CHECK(s->lambda[0] == Approx(expected[i].l1).margin(5e-9));
      CHECK(s->lambda[1] == Approx(expected[i].l2).margin(5e-9));
      CHECK(s->lambda_T == Approx(expected[i].lt).margin(5e-9));
      CHECK(s->active_bounds.empty());
    }
    // Masses: payload 5000 kg on top, each stage's σ respected.
    CHECK(d.masses.initial_mass_kg[1] == Approx(5000 / d.solution.lambda[1]));
    CHECK(d.masses.liftoff_mass_kg == Approx(5000 / d.solution.lambda_T));
    for (int k = 0; k < 2; ++k) {
      const double sigma = d.design.problem.structural_ratio[k];
      CHECK(d.masses.structure_kg[k] / (d.masses.structure_kg[k] + d.masses.propellant_kg[k]) == Approx(sigma));
    }
  }
}

TEST_CASE("three-stage design: every method finds stage 1 should not exist") {
  const DesignReport d = run_design(default_designs()[2]);
  INFO(d.message);
  REQUIRE(d.status == Status::kConverged);
  CHECK_FALSE(d.lagrange.interior.feasible);
  CHECK(d.lagrange.interior.lambda[0] > 1);
  CHECK(d.active_bounds_agree);
  for (const auto* s : {&d.sweep.solution, &d.nlopt.solution, &d.lagrange.solution}) {
    CHECK(s->active_bounds == std::vector<int>{0});
    CHECK(s->lambda[0] == 1.0);
    CHECK(s->lambda_T == Approx(0.035020).margin(5e-7));
  }
  // NLopt's full (bounded) solve already ends on the bound.
  CHECK(d.nlopt.full_lambda[0] >= 1 - 1e-7);
  CHECK(d.max_lambda_difference <= 1e-8);
  CHECK(d.masses.propellant_kg[0] == 0.0);
  CHECK(d.masses.structure_kg[0] == 0.0);
  CHECK(d.masses.liftoff_mass_kg == Approx(5000 / 0.035020).epsilon(2e-5));
  CHECK(d.optimality.bound_multiplier[0] > 0);
}

TEST_CASE("another NLopt algorithm is selectable (augmented Lagrangian, MMA inside)") {
  // Less accurate than SLSQP: it reaches λ to ~1e-6, which the 1e-8
  // agreement check then reports honestly as unverified.
  CaseOptions o;
  o.nlopt.algorithm = libopt::NloptAlgorithm::kAugLagMma;
  o.nlopt.ftol_rel = 1e-12;
  o.nlopt.xtol_rel = 1e-10;
  o.nlopt.feasibility_tolerance = 1e-8;
  o.nlopt.max_evaluations = 5000;
  const DesignReport d = run_design(default_designs()[0], o);
  INFO(d.message << " / " << d.nlopt.full.full_report());
  CHECK(d.nlopt.full.algorithm == "auglag_mma");
  REQUIRE(d.nlopt.solution.lambda.size() == 2);
  CHECK(d.nlopt.solution.lambda[0] == Approx(0.20373897).margin(1e-5));
  CHECK(d.nlopt.solution.lambda_T == Approx(0.01017221).margin(1e-8));
  CHECK((d.status == Status::kConverged || d.status == Status::kUnverified));
}

TEST_CASE("an unreachable design reports the achievable maximum") {
  DesignCase c = default_designs()[0];
  c.problem.delta_v_mps = 16000;
  const DesignReport d = run_design(c);
  CHECK(d.status == Status::kUnreachable);
  CHECK(d.max_delta_v_mps == Approx(14033.9).margin(0.05));
  RunResults results;
  results.tradeoff = run_tradeoff(table1_case());
  results.designs = {d};
  CHECK(exit_code(results) == 3);
  const nlohmann::json j = summary_json(results);
  CHECK(j["status"] == "unreachable");
  CHECK(j["designs"][0]["max_delta_v_mps"].get<double>() == Approx(14033.9).margin(0.05));
  CHECK(j["designs"][0]["lambda"].is_null());
}

TEST_CASE("summary.json reports what docs/stage-mass.md asks for") {
  RunResults results;
  results.tradeoff = run_tradeoff(table1_case());
  for (const auto& c : default_designs()) results.designs.push_back(run_design(c));
  CHECK(exit_code(results) == 0);
  const nlohmann::json j = summary_json(results);
  CHECK(j["status"] == "converged");
  REQUIRE(j["tradeoff"].size() == 4);
  for (const char* key : {"k", "dmL_dms", "dmL_dmp"}) CHECK(j["tradeoff"][0].contains(key));
  REQUIRE(j["designs"].size() == 3);
  for (const auto& d : j["designs"]) {
    for (const char* key : {"name", "lambda", "lambda_T", "stage_propellant_kg", "stage_structure_kg",
                            "liftoff_mass_kg", "active_bounds"}) {
      CHECK(d.contains(key));
    }
  }
  CHECK(j["designs"][2]["active_bounds"][0]["stage"] == 1);
  CHECK(j["designs"][0]["active_bounds"].empty());
  driver::OutputFiles files("unused");
  const auto figures = add_sweep_tables(results, files);
  REQUIRE(figures.size() == 1);
  CHECK(figures[0].panels.size() == 4);  // 2 two-stage sweeps, 8.6 full and reduced
}
