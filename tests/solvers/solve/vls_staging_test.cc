// Staging optimised with the trajectory (vls-4stage with its coast, the
// propellant of stages 1–3 free, AscentOptions::free_staging): the direct
// optimum (measured figures below). Hidden from CI ("[.vls_staging]").
#include <catch2/catch.hpp>

#include <cmath>

#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/problems/vls/vehicle.h"
#include "libopt/solve.h"

using namespace libopt;

TEST_CASE("vls-4stage free staging: the direct optimum", "[.vls_staging]") {
  const vls::Configuration c = vls::named_configuration("vls-4stage");
  // The nominal optimum (indirect, from the cold start) starts both.
  const OcpProblem nominal = vls::make_problem(c);
  SolveOptions o;
  o.method = SolveMethod::kCollocation;
  o.collocation.residual_tolerance = 1e-7;
  const Guess cold = vls::cold_start_guess(c, nominal, 11);
  const SolveResult n = solve(nominal, o, &cold);
  INFO(n.full_report());
  REQUIRE(n.verified);
  const double nominal_mass = n.trajectory.phases.back().x(4, n.trajectory.phases.back().x.cols() - 1);

  vls::AscentOptions staging;
  staging.free_staging = true;
  const OcpProblem free = vls::make_problem(c, staging);
  // Direct from the nominal optimum's states and controls, then the
  // indirect optimum from the direct one (its costate estimates and p).
  Guess plain = to_guess(free, n.trajectory);
  for (auto& ph : plain.phases) ph.lambda.resize(0, 0);
  SolveOptions d;
  d.method = SolveMethod::kDirect;
  const SolveResult dir = solve(free, d, &plain);
  INFO(dir.full_report());
  WARN("direct: " << dir.brief_report() << "; p = " << dir.free_parameters.transpose());
  REQUIRE(dir.verified);
  auto final_mass = [](const SolveResult& r) {
    const auto& last = r.trajectory.phases.back();
    return last.x(4, last.x.cols() - 1);
  };
  // Measured: m(t_f) 485.075 kg nominal, 690.67 kg with the staging free;
  // p3 ends at its lower bound (0.6 · 4452 kg): less stage-3 structure to
  // carry, the Δv moving to stages 1–2 and the remainder to stage 4.
  CHECK(final_mass(dir) > nominal_mass + 150.0);
  CHECK(std::abs(dir.free_parameters(2) - 0.6 * 4452.0) < 1e-6 * 4452.0);
  // The coast before stage 4 collapses (t_ignition = t_burnout 3: an active
  // bound on its length), so the indirect counterpart is the statement
  // without the coast, p3 held at its bound: vls_ascent's optimise_staging
  // (tests/examples/vls_ascent/staging_test.cc).
  const Eigen::VectorXd& t = dir.trajectory.event_times;
  CHECK(t(4) - t(3) < 1e-3);
}

