// The VLS ascent solved with no person in the loop, verified, and checked
// against the thesis and between the two indirect back-ends.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "ascent_solver.h"

using namespace libopt;
using vls_ascent::AscentResult;
using AscentOptions = vls_ascent::SolveOptions;

namespace {

double final_mass(const AscentResult& r) {
  const auto& last = r.trajectory.phases.back();
  return last.x(4, last.x.cols() - 1);
}
double final_time(const AscentResult& r) {
  return r.trajectory.event_times(r.trajectory.event_times.size() - 1);
}

void require_verified(const AscentResult& r) {
  INFO(r.message);
  REQUIRE(r.status == Status::kConverged);
  const auto& v = r.verification;
  CHECK(v.passed);
  CHECK(v.boundary_residual_max <= 1e-8);
  CHECK(v.hamiltonian_max_abs <= 1e-6);
  CHECK(v.min_hamiltonian_curvature > 0);
  CHECK(std::abs(v.resimulation_error_r_m) <= 100.0);
  CHECK(std::abs(v.resimulation_error_u_mps) <= 0.1);
  CHECK(std::abs(v.resimulation_error_v_mps) <= 0.1);
  CHECK(v.last_stage_propellant_used_kg <= v.last_stage_propellant_kg);
}

}  // namespace

TEST_CASE("thesis configuration from a cold start: collocation and shooting agree, near the thesis") {
  const vls::Configuration c = vls::named_configuration("thesis");
  AscentOptions collocation;
  const AscentResult a = vls_ascent::solve_ascent(c, collocation);
  require_verified(a);
  // The thesis reports 325.95 s and 2913.97 kg from its own code; the spec
  // expects agreement within a few kg and a fraction of a second.
  CHECK(std::abs(final_time(a) - 325.95) < 1.0);
  CHECK(std::abs(final_mass(a) - 2913.97) < 15.0);
  // Staging when the propellant is gone: 63 s and 125 s.
  CHECK(a.trajectory.event_times(1) == Approx(63.0).epsilon(1e-9));
  CHECK(a.trajectory.event_times(2) == Approx(125.0).epsilon(1e-9));

  AscentOptions shooting;
  shooting.method = "shooting";
  shooting.threads = 2;
  const AscentResult b = vls_ascent::solve_ascent(c, shooting);
  require_verified(b);
  CHECK(final_mass(b) == Approx(final_mass(a)).epsilon(1e-6));
  CHECK(final_time(b) == Approx(final_time(a)).epsilon(1e-6));

  // The direct path (Ipopt) on the same statement, verified by re-simulation,
  // agrees with the indirect optimum to 1e-5; its handoff converges the
  // exact indirect solution.
  AscentOptions direct;
  direct.method = "direct";
  const AscentResult d = vls_ascent::solve_ascent(c, direct);
  INFO(d.message);
  REQUIRE(d.status == Status::kConverged);
  CHECK(final_mass(d) == Approx(final_mass(a)).epsilon(1e-5));
  direct.method = "direct+indirect";
  const AscentResult h = vls_ascent::solve_ascent(c, direct);
  require_verified(h);
  CHECK(final_mass(h) == Approx(final_mass(a)).epsilon(1e-7));
}

TEST_CASE("vls-4stage with its coast: maximum final mass, verified") {
  const AscentResult r = vls_ascent::solve_ascent(vls::named_configuration("vls-4stage"), {});
  require_verified(r);
  const double coast = r.trajectory.event_times(4) - r.trajectory.event_times(3);
  // The verified optimum (collocation at defect 1e-6; the 3-D model due
  // east gives the same 485.0749 kg): a 427.7 s coast to apogee before
  // stage-4 ignition and a 58.07 kg margin over the 427 kg satellite.
  CHECK(coast == Approx(427.6631).epsilon(1e-5));
  CHECK(final_mass(r) == Approx(485.074895).epsilon(1e-7));
  CHECK(final_time(r) == Approx(677.65543).epsilon(1e-7));
}

// The direct path from the same cold start. Without the coast's bound
// r ≥ R_E (vls::make_problem) it ended in a worse local optimum whose coast
// of 2344 s fell to r = 1806 km, through the Earth (m_f = 471.2 kg), and
// passed re-simulation. Measured: 485.075066 kg, coast 427.66314 s, in
// 59 Ipopt iterations, 0.8 s (Release), with the driver's restart of the
// first mesh under the monotone barrier rule after 40 iterations; 240
// iterations and about 20 s without it.
TEST_CASE("vls-4stage by the direct path: above the surface, the collocation optimum") {
  AscentOptions o;
  o.method = "direct";
  const AscentResult r = vls_ascent::solve_ascent(vls::named_configuration("vls-4stage"), o);
  INFO(r.message);
  REQUIRE(r.status == Status::kConverged);
  const vls::Configuration c = vls::named_configuration("vls-4stage");
  double lowest = INFINITY;
  for (const auto& p : r.trajectory.phases) lowest = std::min(lowest, p.x.row(0).minCoeff());
  CHECK(lowest >= c.environment.earth_radius_m - 1e-6);
  // Within 2e-4 kg and 1 ms of the collocation optimum above: the
  // direct mesh's discretisation error.
  CHECK(final_mass(r) == Approx(485.074895).margin(2e-4));
  CHECK(r.trajectory.event_times(4) - r.trajectory.event_times(3) == Approx(427.6631).margin(1e-3));
  CHECK(r.iterations <= 60);  // the restart taken (240 without it)
}

TEST_CASE("nominal-3stage and vls-4stage without coast are diagnosed unreachable with evidence") {
  SECTION("nominal-3stage") {
    const AscentResult r = vls_ascent::solve_ascent(vls::named_configuration("nominal-3stage"), {});
    INFO(r.message);
    CHECK(r.status == Status::kUnreachable);
    CHECK_FALSE(r.reachability.budget.sufficient());
    CHECK(r.reachability.propellant_needed_kg > r.reachability.propellant_available_kg);
    CHECK_THAT(r.message, Catch::Contains("burns more last-stage propellant"));
    // The minimum-violation solve ends with every stage burned out (the
    // lift-off mass less all propellant and dropped structure) short of
    // the orbit's speed.
    const auto& reach = r.reachability;
    INFO(reach.closest_message);
    REQUIRE(reach.closest_converged);
    CHECK(reach.closest_mass_kg == Approx(50591.0 - 28888 - 5922 - 7184 - 1664 - 4452).margin(1e-3));
    CHECK(reach.closest_time_s == Approx(63.0 + 62.0 + 58.0).margin(1e-3));
    CHECK(reach.miss_v_mps < -500.0);
  }
  SECTION("vls-4stage, coast switched off") {
    vls::Configuration c = vls::named_configuration("vls-4stage");
    c.mission.coast_before_last_stage = false;
    const AscentResult r = vls_ascent::solve_ascent(c, {});
    INFO(r.message);
    CHECK(r.status == Status::kUnreachable);
    // Δv to spare, and still out of reach: the budget check alone cannot tell.
    CHECK(r.reachability.budget.sufficient());
    CHECK(r.reachability.propellant_needed_kg > r.reachability.propellant_available_kg);
    const auto& reach = r.reachability;
    INFO(reach.closest_message);
    REQUIRE(reach.closest_converged);
    CHECK(reach.closest_mass_kg == Approx(427.0).margin(1e-3));  // stage 4 burned out
    CHECK(std::abs(reach.miss_r_m) + 1e3 * std::abs(reach.miss_u_mps) + 1e3 * std::abs(reach.miss_v_mps) > 1e3);
  }
}
