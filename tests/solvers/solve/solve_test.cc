// libopt::solve with default options and no guess, on problems written
// only as statements, against their reference answers.
#include <catch2/catch.hpp>

#include <cmath>

#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/vehicle.h"
#include "libopt/solve.h"
#include "textbook_problems.h"

using namespace libopt;
using namespace libopt::testing;

namespace {

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

void require_verified(const SolveResult& r) {
  INFO(r.full_report());
  REQUIRE(r.status == Status::kConverged);
  REQUIRE(r.verified);
  REQUIRE(r.verification.passed);
}

}  // namespace

TEST_CASE("solve: orbit transfer, default options, no guess", "[solve]") {
  const SolveResult r = solve(orbit_raising::make_problem());
  require_verified(r);
  CHECK(r.method == "collocation");
  // The objective as stated: min −r(t_f).
  CHECK(relative(-r.objective, 1.5252777007) < 1e-8);
  const auto& last = r.trajectory.phases.back();
  CHECK(std::abs(last.x(0, last.x.cols() - 1) - 1.5252777007) < 1e-8);
}

TEST_CASE("solve: brachistochrone to (10 m, -5 m) matches the cycloid", "[solve]") {
  const SolveResult r = solve(make_brachistochrone());
  require_verified(r);
  const double t_ref = brachistochrone_time();
  INFO("t_f = " << r.objective << ", cycloid " << t_ref);
  CHECK(relative(r.objective, t_ref) < 1e-8);
  CHECK(relative(r.trajectory.event_times(1), t_ref) < 1e-8);
}

TEST_CASE("solve: Zermelo's problem with a linear current matches the closed form", "[solve]") {
  const SolveResult r = solve(make_zermelo());
  require_verified(r);
  const double t_ref = zermelo_time();
  INFO("t_f = " << r.objective << ", closed form " << t_ref);
  CHECK(relative(r.objective, t_ref) < 1e-8);
}

TEST_CASE("solve: hypersensitive problem, direct and indirect agree", "[solve]") {
  const OcpProblem p = make_hypersensitive();
  const SolveResult indirect = solve(p);
  require_verified(indirect);
  CHECK(indirect.method == "collocation");
  SolveOptions direct_only;
  direct_only.method = SolveMethod::kDirect;
  // The open-loop re-simulation of a hypersensitive problem amplifies the
  // discretisation error: the direct answer needs a finer mesh to verify.
  direct_only.direct.mesh_tolerance = 1e-8;
  const SolveResult direct = solve(p, direct_only);
  require_verified(direct);
  INFO("indirect " << indirect.objective << ", direct " << direct.objective);
  CHECK(relative(direct.objective, indirect.objective) < 1e-7);
}

TEST_CASE("solve: VLS thesis ascent from the statement alone", "[solve][vls]") {
  const vls::Configuration c = vls::named_configuration("thesis");
  const SolveResult r = solve(vls::make_problem(c));
  require_verified(r);
  const auto& last = r.trajectory.phases.back();
  const double mf = last.x(4, last.x.cols() - 1);
  // The verified indirect optimum of the driver (README): 2907.656603 kg.
  CHECK(relative(mf, 2907.656603) < 1e-8);
}
