// Table 1 (Tewari Example 8.4) by the closed forms and by AD.
#include "libopt/problems/stage_mass/tradeoff.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cases.h"
#include "libopt/problems/stage_mass/scalar_root.h"

using namespace libopt::stage_mass;

TEST_CASE("the closed forms reproduce Table 1 from its rounded masses") {
  const StageMasses v = stage_mass_test::table1_vehicle();
  const TradeoffDerivatives d = tradeoff_closed_form(v);
  double worst = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    worst = std::max(worst, std::fabs(d.dmL_dms[k] - stage_mass_test::kTable1DmLdms[k]));
    worst = std::max(worst, std::fabs(d.dmL_dmp[k] - stage_mass_test::kTable1DmLdmp[k]));
  }
  CHECK(worst <= 2e-6);  // the lecture printed derivatives of unrounded masses
  CHECK(d.dmL_dms[3] == -1.0);
  CHECK(d.dmL_dmp[3] == Approx(0.14776976).margin(5e-9));
  // Propellant always buys payload, structure always costs it.
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(d.dmL_dmp[k] > 0);
    CHECK(d.dmL_dms[k] < 0);
  }
}

TEST_CASE("AD of the rocket equation agrees with the closed forms") {
  const StageMasses v = stage_mass_test::table1_vehicle();
  const TradeoffDerivatives c = tradeoff_closed_form(v);
  const TradeoffDerivatives a = tradeoff_autodiff(v);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(a.dmL_dms[k] == Approx(c.dmL_dms[k]).margin(1e-10));
    CHECK(a.dmL_dmp[k] == Approx(c.dmL_dmp[k]).margin(1e-10));
  }
}

TEST_CASE("the derivatives predict the payload change of a finite re-solve") {
  // Add 1 kg of propellant to stage k and solve for the payload that keeps Δv.
  const StageMasses v = stage_mass_test::table1_vehicle();
  const double dv0 = v.delta_v_mps();
  const TradeoffDerivatives d = tradeoff_autodiff(v);
  for (std::size_t k = 0; k < 4; ++k) {
    StageMasses w = v;
    const double h = 1.0;
    w.propellant_kg[k] += h;
    auto residual = [&](double payload) {
      StageMasses u = w;
      u.payload_kg = payload;
      return u.delta_v_mps() - dv0;
    };
    const RootResult root = brent_root(residual, v.payload_kg - 50, v.payload_kg + 50);
    REQUIRE(root.converged);
    CHECK((root.x - v.payload_kg) / h == Approx(d.dmL_dmp[k]).epsilon(1e-4));
  }
}

TEST_CASE("impossible vehicles are rejected with what to change") {
  CHECK_THROWS_WITH(StageMasses::from_initial_final({}, {}, {}, 1.0),
                    "the vehicle has no stages: give at least one stage");
  CHECK_THROWS_WITH(StageMasses::from_initial_final({3000}, {100, 50}, {40}, 1.0),
                    "the vehicle has 1 exhaust velocities, 2 initial masses and 1 final masses: "
                    "give one of each per stage");
  CHECK_THROWS_WITH(StageMasses::from_initial_final({3000, 3000}, {100, 50}, {40, 20}, 1.0),
                    "stage 0: final mass 40 kg is below the next stage's initial mass 50 kg; each "
                    "stage's final mass must include everything above it");
  CHECK_THROWS_WITH(StageMasses::from_initial_final({3000}, {100}, {100}, 1.0),
                    "stage 0: propellant mass must be positive and finite (got 0 kg); a stage "
                    "without propellant gives no delta-v");
  StageMasses v = stage_mass_test::table1_vehicle();
  v.exhaust_velocity_mps[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(tradeoff_closed_form(v), "stage 2: exhaust velocity is nan; give a finite value in m/s");
  v = stage_mass_test::table1_vehicle();
  v.payload_kg = 0;
  CHECK_THROWS_WITH(tradeoff_autodiff(v), "payload mass must be positive and finite (got 0 kg)");
  v = stage_mass_test::table1_vehicle();
  v.structure_kg.pop_back();
  CHECK_THROWS_AS(tradeoff_autodiff(v), std::invalid_argument);
}
