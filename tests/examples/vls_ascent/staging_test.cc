// vls_ascent --optimize-staging (staging.h): vls-4stage with the
// propellant of stages 1-3 optimised with the trajectory, on both paths,
// with the parameter conditions and the finite-difference check.
// Hidden from CI ("[.vls_staging]", about a minute); figures in docs/staging.md.
#include <catch2/catch.hpp>

#include <cmath>

#include "ascent_solver.h"
#include "libopt/parameter_analysis.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/vehicle.h"
#include "solve_options.h"
#include "staging.h"

using namespace libopt;

TEST_CASE("vls-4stage free staging: direct and indirect agree, conditions verified, FD check",
          "[.vls_staging]") {
  const vls::Configuration c = vls::named_configuration("vls-4stage");
  vls_ascent::SolveOptions o;
  o.residual_tolerance = 1e-7;
  const vls_ascent::AscentResult nominal = vls_ascent::solve_ascent(c, o);
  REQUIRE(nominal.status == Status::kConverged);
  const vls_ascent::StagingResult r = vls_ascent::optimise_staging(c, o, nominal);
  INFO(r.message << "\n" << r.indirect.full_report() << "\n" << r.direct.full_report());
  REQUIRE(r.direct.verified);
  REQUIRE(r.indirect.verified);
  REQUIRE(r.status == Status::kConverged);
  WARN("m_f direct " << r.final_mass_direct_kg << ", indirect " << r.final_mass_indirect_kg << ", p "
                     << r.direct.free_parameters.transpose() << " / " << r.indirect.free_parameters.transpose()
                     << ", coast " << r.coast_s << " s, wall " << r.direct_wall_time_s << " / "
                     << r.indirect_wall_time_s << " s");
  CHECK(std::abs(r.final_mass_indirect_kg - r.final_mass_direct_kg) <= 1e-5 * r.final_mass_indirect_kg);
  // The rocket-equation design cannot be flown: the closest reachable state
  // (measured: on the ground at stage-3 burnout, 6093.5 m/s short in
  // horizontal speed, stage 4 unburnt) is the evidence.
  CHECK(r.idealised.margin_kg == Approx(1007.747).epsilon(1e-5));
  CHECK(r.idealised_flown_status == Status::kUnreachable);
  REQUIRE(r.idealised_closest_solved);
  CHECK(r.idealised_miss_v_mps == Approx(-6093.5).epsilon(1e-3));
  CHECK(r.idealised_closest_mass_kg == Approx(20993.6).epsilon(1e-5));
  for (int j = 0; j < 3; ++j)
    CHECK(std::abs(r.indirect.free_parameters(j) - r.direct.free_parameters(j)) <=
          1e-4 * r.indirect.free_parameters(j));
  // The parameter conditions on the indirect solution (p3 held at its bound).
  REQUIRE(r.indirect.verification.find("parameter_stationarity"));
  CHECK(r.indirect.verification.find("parameter_stationarity")->passed);
  CHECK(r.indirect.verification.find("parameter_bounds")->passed);
  CHECK(r.active_bounds.size() == 1);
  // Finite differences: re-solves with each p perturbed and fixed (p3
  // one-sided, into its interval, predicted by its multiplier).
  const OcpProblem problem = [&] {
    vls::Configuration ci = c;
    ci.mission.coast_before_last_stage = !r.coast_collapsed;
    vls::AscentOptions ao;
    ao.free_staging = true;
    return vls::make_problem(ci, ao);
  }();
  Eigen::VectorXd dJ;
  REQUIRE(parameter_gradient(problem, r.indirect.trajectory, &dJ));
  libopt::SolveOptions so = vls_ascent::solve_options(o);
  so.method = SolveMethod::kCollocation;
  const PerturbationCheck fd = check_parameter_perturbations(problem, r.indirect, dJ, so);
  WARN(fd.report() << "wall " << fd.wall_time_s << " s");
  CHECK(fd.passed);
}
