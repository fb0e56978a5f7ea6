// DirectSummary's time split (evaluation callbacks, Ipopt, mesh
// refinement): each part measured, and together within the wall time. The
// parts are timings, so only their consistency is checked, never a figure.

#include <catch2/catch.hpp>

#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

TEST_CASE("direct time split: evaluations, Ipopt and refinement add up to at most the wall time") {
  const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  const DirectResult r = solve_direct(orbit_raising::make_problem(), &guess, DirectOptions{});
  const DirectSummary& s = r.summary;
  INFO(s.full_report());
  REQUIRE(r.status == Status::kConverged);
  REQUIRE(s.refinements >= 1);  // so that the refinement timer ran
  CHECK(s.evaluation_time_s > 0.0);
  CHECK(s.ipopt_time_s > 0.0);
  CHECK(s.mesh_time_s > 0.0);
  CHECK(s.evaluation_time_s + s.ipopt_time_s + s.mesh_time_s <= s.wall_time_s);
}

TEST_CASE("direct time split on a fixed mesh: every part measured, within the wall time") {
  DirectOptions o;
  o.mesh_refinement = false;
  const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  const DirectResult r = solve_direct(orbit_raising::make_problem(), &guess, o);
  REQUIRE(r.status == Status::kConverged);
  // One error estimate of the final mesh is still computed (for the
  // report), but no refinement pass.
  const DirectSummary& s = r.summary;
  CHECK(s.mesh_time_s < s.wall_time_s);
  CHECK(s.evaluation_time_s + s.ipopt_time_s + s.mesh_time_s <= s.wall_time_s);
  CHECK(r.summary.evaluation_time_s > 0.0);
  CHECK(r.summary.ipopt_time_s > 0.0);
}
