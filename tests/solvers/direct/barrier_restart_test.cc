// DirectOptions::barrier_restart_iterations: a first mesh not converged
// within the cap starts again with Ipopt's monotone barrier rule, and the
// restarted solve reaches the same optimum. Off by default, and when the
// caller chooses the rule.

#include <catch2/catch.hpp>

#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

DirectResult orbit(const DirectOptions& options) {
  const OcpProblem ocp = orbit_raising::make_problem();
  const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  return solve_direct(ocp, &guess, options);
}

double final_radius(const DirectResult& r) { return r.phases[0].x(0, r.phases[0].x.cols() - 1); }

}  // namespace

TEST_CASE("direct: a first mesh over the restart cap is solved again with the monotone barrier rule") {
  const DirectResult plain = orbit(DirectOptions{});
  REQUIRE(plain.status == Status::kConverged);
  CHECK(plain.summary.barrier_restarts == 0);
  // Its first mesh takes 19 of its 25 iterations: over a cap of 5.
  REQUIRE(plain.summary.iterations == 25);

  DirectOptions capped;
  capped.barrier_restart_iterations = 5;
  const DirectResult restarted = orbit(capped);
  INFO(restarted.summary.full_report());
  REQUIRE(restarted.status == Status::kConverged);
  CHECK(restarted.summary.barrier_restarts == 1);
  // The 5 capped iterations are counted with the rest (measured: 5 + 25).
  CHECK(restarted.summary.iterations > 5);
  CHECK(restarted.summary.iterations <= 30);
  CHECK(final_radius(restarted) == Approx(final_radius(plain)).epsilon(1e-7));
  CHECK(restarted.summary.full_report().find("barrier restarts:     1") != std::string::npos);

  // The caller's own rule wins: no restart.
  DirectOptions chosen = capped;
  chosen.ipopt_string_options["mu_strategy"] = "adaptive";
  const DirectResult kept = orbit(chosen);
  REQUIRE(kept.status == Status::kConverged);
  CHECK(kept.summary.barrier_restarts == 0);
  CHECK(kept.summary.iterations == plain.summary.iterations);

  // A cap above the first mesh's iterations changes nothing.
  DirectOptions loose;
  loose.barrier_restart_iterations = 200;
  const DirectResult same = orbit(loose);
  CHECK(same.summary.barrier_restarts == 0);
  CHECK(same.summary.iterations == plain.summary.iterations);
  CHECK(final_radius(same) == final_radius(plain));

  // A budget too small for every rule: all three attempts run (adaptive
  // to the cap, monotone, adaptive with the whole budget) and the solve
  // ends at the iteration limit, every attempt counted.
  DirectOptions tight;
  tight.barrier_restart_iterations = 3;
  tight.max_iterations = 6;
  const DirectResult spent = orbit(tight);
  CHECK(spent.status == Status::kMaxIterations);
  CHECK(spent.summary.barrier_restarts == 2);
  CHECK(spent.summary.iterations == 3 + 6 + 6);

  // A caller's own Ipopt max_iter would override the cap: no restart.
  DirectOptions budget = capped;
  budget.ipopt_integer_options["max_iter"] = 3000;
  CHECK(orbit(budget).summary.barrier_restarts == 0);

  DirectOptions negative;
  negative.barrier_restart_iterations = -1;
  std::string why;
  CHECK_FALSE(negative.validate(&why));
  CHECK(why.find("barrier_restart_iterations") != std::string::npos);
}
