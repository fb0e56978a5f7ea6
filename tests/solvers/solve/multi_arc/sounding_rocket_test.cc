// Maximum apogee of a sounding rocket with drag (problems/sounding_rocket):
// full thrust – singular – coast, detected from a direct solution and
// solved on that structure by both paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>

#include "libopt/arc_structure.h"
#include "libopt/multi_arc_solve.h"
#include "libopt/problems/sounding_rocket.h"

using namespace libopt;

TEST_CASE("multi-arc: sounding rocket, bang-singular-bang", "[multi_arc][singular][rocket]") {
  const OcpProblem ocp = sounding_rocket::make_problem();
  DirectOptions dopt;
  dopt.nodes = 61;
  dopt.max_refinements = 3;  // enough for the structure
  const DirectResult d = solve_direct(ocp, nullptr, dopt);
  REQUIRE((d.status == Status::kConverged || d.status == Status::kMeshLimit));
  OcpTrajectory dt = to_trajectory(d);
  dt.nu = d.nu_physical;
  const ArcStructure structure = detect_arc_structure(ocp, dt);
  WARN("direct: " << d.summary.brief_report() << "; structure " << structure.description);
  const std::vector<ArcPlan> plans = arc_plans(structure.arcs(), ocp);
  REQUIRE(plans.size() == 1);
  REQUIRE(plans[0].kinds == std::vector<ArcKind>{ArcKind::kUpperBound, ArcKind::kSingular, ArcKind::kLowerBound});

  const MultiArcResult r = solve_multi_arc(ocp, plans, to_guess(ocp, dt));
  INFO(r.message);
  INFO("direct on the structure: " << r.direct.step.message);
  INFO("indirect: " << r.indirect.step.message);
  REQUIRE(r.direct.solved);
  REQUIRE(r.indirect.solved);
  const Eigen::VectorXd& ti = r.indirect.trajectory.event_times;
  const Eigen::VectorXd& td = r.direct.trajectory.event_times;
  WARN(std::setprecision(10) << "sounding rocket: indirect J = " << r.indirect.objective << " switches " << ti(1) << ", " << ti(2)
                                        << ", t_f " << ti(3) << "; direct J = " << r.direct.objective << " switches "
                                        << td(1) << ", " << td(2) << ", t_f " << td(3) << "; kelley "
                                        << r.conditions.kelley << ", |S| singular " << r.conditions.singular_residual
                                        << "; walls direct " << r.direct.step.wall_time_s << " s, indirect "
                                        << r.indirect.step.wall_time_s << " s; "
                                        << r.indirect.verification.failures());
  CHECK(r.indirect.verification.passed);
  // Measured: apogee 81784.007 m, switches 18.94917 s and 58.57376 s, t_f
  // 160.28126 s (indirect, verified).
  CHECK(std::abs(-r.indirect.objective - 81784.007) < 0.01);
  CHECK(std::abs(ti(1) - 18.94917) < 1e-4);
  CHECK(std::abs(ti(2) - 58.57376) < 1e-4);
  CHECK(std::abs(ti(3) - 160.28126) < 1e-3);
  // The singular arc is at least 20 % of the powered flight.
  CHECK((ti(2) - ti(1)) / ti(2) > 0.2);
  CHECK(r.conditions.kelley > 0.0);
  // The direct re-solve, regularised on the singular arc (control-rate
  // weight continued 1e-2 → 1e-7), agrees with the indirect answer within
  // the acceptance figures: objective 1e-6, switching times 1e-4 relative
  // (measured 8.8e-8; 3.4e-6 and 8.5e-5: the exit junction's error falls
  // like the square root of the weight), and re-simulates.
  CHECK(r.direct.rate_weight == 1e-7);
  CHECK_FALSE(r.direct.ringing);
  CHECK(std::abs(r.direct.objective / r.indirect.objective - 1.0) < 1e-6);
  CHECK(std::abs(td(1) / ti(1) - 1.0) < 1e-4);
  CHECK(std::abs(td(2) / ti(2) - 1.0) < 1e-4);
  CHECK(std::abs(td(3) / ti(3) - 1.0) < 1e-6);
  CHECK(r.direct.verification.passed);
  CHECK_THAT(r.direct.remarks, Catch::Contains("regularised"));
}

TEST_CASE("multi-arc: sounding rocket, the unregularised direct re-solve rings and says so",
          "[multi_arc][singular][rocket]") {
  const OcpProblem ocp = sounding_rocket::make_problem();
  // The structure itself (no direct solve needed for the test's point).
  const std::vector<ArcPlan> plans{
      ArcPlan{0, 0, {ArcKind::kUpperBound, ArcKind::kSingular, ArcKind::kLowerBound}, {17.0, 60.0}}};
  MultiArcOptions mo;
  mo.singular_rate_weights.clear();
  mo.indirect = false;
  const MultiArcResult r = solve_multi_arc(ocp, plans, default_guess(ocp), {}, mo);
  INFO(r.direct.step.message);
  REQUIRE(r.direct.solved);
  CHECK(r.direct.rate_weight == 0.0);
  CHECK(r.direct.ringing);
  WARN("unregularised: J = " << r.direct.objective << ", switches " << r.direct.trajectory.event_times(1) << ", "
                             << r.direct.trajectory.event_times(2) << "; " << r.direct.remarks);
  CHECK_THAT(r.direct.remarks, Catch::Contains("rings") && Catch::Contains("singular_rate_weights"));
}
