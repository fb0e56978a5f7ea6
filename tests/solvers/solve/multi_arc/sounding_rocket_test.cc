// Maximum apogee of a sounding rocket with drag (problems/sounding_rocket):
// full thrust – singular – coast, detected from a direct solution and
// solved on that structure by both paths.
#include <catch2/catch.hpp>

#include <cmath>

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
  WARN("sounding rocket: indirect J = " << r.indirect.objective << " switches " << ti(1) << ", " << ti(2)
                                        << ", t_f " << ti(3) << "; direct J = " << r.direct.objective << " switches "
                                        << td(1) << ", " << td(2) << ", t_f " << td(3) << "; kelley "
                                        << r.conditions.kelley << ", |S| singular " << r.conditions.singular_residual
                                        << "; walls direct " << r.direct.step.wall_time_s << " s, indirect "
                                        << r.indirect.step.wall_time_s << " s; "
                                        << r.indirect.verification.failures());
  CHECK(r.indirect.verification.passed);
  // Measured: apogee 81784.0 m, switches 18.9492 s and 58.5738 s, t_f
  // 160.281 s. The direct re-solve on the structure agrees on the apogee
  // to 5.0e-6 but not on the switching times (13.85 s, 60.98 s): the
  // objective is flat in the junction position of a singular arc, and the
  // transcription's singular control is not determined (see docs/bang-bang.md).
  CHECK(std::abs(-r.indirect.objective - 81784.0) < 0.5);
  CHECK(std::abs(ti(1) - 18.9492) < 1e-3);
  CHECK(std::abs(ti(2) - 58.5738) < 1e-3);
  CHECK(std::abs(ti(3) - 160.281) < 1e-2);
  CHECK(std::abs(r.direct.objective / r.indirect.objective - 1.0) < 1e-5);
  (void)td;
  // The singular arc is at least 20 % of the powered flight.
  CHECK((ti(2) - ti(1)) / ti(2) > 0.2);
  CHECK(r.conditions.kelley > 0.0);
}
