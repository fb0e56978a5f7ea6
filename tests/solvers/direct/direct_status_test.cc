// solve_direct's statuses and messages, its log output, and a two-phase
// problem with a jump and a free interface time (known optimum).

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "two_phase_jump.h"

using namespace libopt;

namespace {

struct NanPhase {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0) * std::numeric_limits<double>::quiet_NaN();
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return u(0) * u(0);
  }
};

}  // namespace

TEST_CASE("direct: two phases with a jump and a free interface time") {
  const OcpProblem ocp = testing::make_two_phase_jump_problem();
  DirectOptions options;
  options.phase_nodes = {6, 9};
  const DirectResult r = solve_direct(ocp, nullptr, options);
  INFO(r.summary.full_report());
  REQUIRE(r.status == Status::kConverged);
  CHECK(r.summary.objective == Approx(1.0).epsilon(1e-8));
  CHECK(r.event_times(1) == Approx(1.0).epsilon(1e-7));
  const Eigen::MatrixXd& x0 = r.phases[0].x;
  CHECK(x0(0, x0.cols() - 1) == Approx(1.0).epsilon(1e-7));
  CHECK(r.phases[1].x(0, 0) == Approx(1.5).epsilon(1e-7));
  CHECK(r.phases[0].u(0, 3) == Approx(1.0).epsilon(1e-7));
  CHECK(r.phases[1].u(0, 3) == Approx(0.5).epsilon(1e-7));
  // λ = −1 in both phases (exact: constant costate, linear dynamics).
  CHECK((r.phases[0].lambda.array() + 1.0).abs().maxCoeff() < 1e-7);
  CHECK((r.phases[1].lambda.array() + 1.0).abs().maxCoeff() < 1e-7);
  // Handoff to collocation.
  const IndirectMpbvp bvp(ocp);
  const CollocationResult c = solve_collocation(bvp, to_indirect_guess(bvp, r));
  INFO(c.summary.full_report());
  REQUIRE(c.summary.status == Status::kConverged);
  CHECK(bvp.scaled_event_time(1, c.solution.parameters) == Approx(1.0).epsilon(1e-8));
  CHECK(c.summary.newton_iterations <= 3);
}

TEST_CASE("direct: control bounds that cannot reach the final state give kInfeasible") {
  // |u| <= 0.1 reaches at most x(2) = 0.1 t1 + 0.5 + 0.05 (2 - t1) <= 0.7 < 1.75.
  const OcpProblem base = testing::make_two_phase_jump_problem();
  OcpProblem ocp;
  for (int k = 0; k < 2; ++k) {
    PhaseOptions opt = base.phase_options(k);
    opt.control_lower = Eigen::VectorXd::Constant(1, -0.1);
    opt.control_upper = Eigen::VectorXd::Constant(1, 0.1);
    ocp.add_phase(make_phase(testing::ScaledControlPhase{k == 0 ? 1.0 : 0.5}), opt);
  }
  for (int e = 0; e < 3; ++e) {
    ocp.set_event(e, std::shared_ptr<const EventModel>(&base.event(e), [](const EventModel*) {}),
                  base.event_time(e), base.event_options(e));
  }
  DirectOptions options;
  options.nodes = 6;
  options.max_iterations = 500;
  const DirectResult r = solve_direct(ocp, nullptr, options);
  INFO(r.summary.full_report());
  CHECK(r.status == Status::kInfeasible);
  CHECK(r.summary.message.find("infeasib") != std::string::npos);
}

TEST_CASE("direct: the iteration limit gives kMaxIterations") {
  DirectOptions options;
  options.nodes = 11;
  options.max_iterations = 2;
  const DirectResult r = solve_direct(orbit_raising::make_problem(), nullptr, options);
  INFO(r.summary.full_report());
  CHECK(r.status == Status::kMaxIterations);
  CHECK(r.summary.iterations == 2);
  CHECK(r.summary.ipopt_status == "maximum_iterations_exceeded");
  // Two iterations evaluate g and its Jacobian at the start and at each of
  // the (at least two) trial points; the Hessian once per iteration.
  CHECK(r.summary.constraint_evaluations >= 3);
  CHECK(r.summary.jacobian_evaluations >= 3);
  CHECK(r.summary.hessian_evaluations >= 2);
}

TEST_CASE("direct: NaN from the dynamics gives kNanDetected") {
  OcpProblem ocp;
  ocp.add_phase(make_phase(NanPhase{}));
  ocp.set_event(0, make_event(testing::FixState{0.0, true}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(testing::FixState{1.0, false}), EventTime::fixed(1.0));
  DirectOptions options;
  options.nodes = 5;
  const DirectResult r = solve_direct(ocp, nullptr, options);
  INFO(r.summary.full_report());
  CHECK(r.status == Status::kNanDetected);
  // The message names the phase, the point and the function.
  CHECK_THAT(r.summary.message,
             Catch::Contains("(first at phase 0 point 0 (node, tau = 0, t = 0 s): dynamics not finite)"));
}

TEST_CASE("direct: invalid options and guesses give kInvalidInput with a message") {
  const OcpProblem ocp = orbit_raising::make_problem();
  DirectOptions options;
  options.nodes = 1;
  DirectResult r = solve_direct(ocp, nullptr, options);
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid options: nodes must be at least 2 (got 1)");

  options = {};
  options.phase_nodes = {5, 5};
  r = solve_direct(ocp, nullptr, options);
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid options: phase_nodes has 2 entries for 1 phases");

  std::vector<StateGuess> guess(1);
  guess[0].tau = Eigen::VectorXd::LinSpaced(3, 0.0, 1.0);
  guess[0].x = Eigen::MatrixXd::Ones(3, 3);  // 3 states, the phase has 4
  r = solve_direct(ocp, &guess, DirectOptions{});
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.summary.message ==
        "solve_direct: guess of phase 0: x must be 4 x tau.size() with at least two points");

  std::string why;
  DirectOptions bad;
  bad.tolerance = -1.0;
  CHECK_FALSE(bad.validate(&why));
  CHECK(why == "tolerance must be positive");

  bad = {};
  bad.max_barrier_parameter = -1e-3;
  CHECK_FALSE(bad.validate(&why));
  CHECK(why == "max_barrier_parameter must be non-negative (0: Ipopt's default)");
  bad.max_barrier_parameter = NAN;
  r = solve_direct(ocp, nullptr, bad);
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid options: max_barrier_parameter must be non-negative (0: Ipopt's default)");
}

// Whether it helps is shown where it matters, the VLS ascent's q-capped
// rate form (docs/vls-ascent.md); on this problem Ipopt's barrier stays
// below 1e-6 after its first iteration either way.
TEST_CASE("direct: max_barrier_parameter reaches Ipopt as mu_max") {
  DirectOptions options;
  options.nodes = 15;
  options.mesh_refinement = false;
  options.max_barrier_parameter = 1e-3;
  options.print_level = 5;
  options.ipopt_string_options["print_user_options"] = "yes";
  std::vector<std::string> lines;
  options.log = [&](LogLevel, const std::string& line) { lines.push_back(line); };
  const DirectResult r = solve_direct(orbit_raising::make_problem(), nullptr, options);
  REQUIRE(r.status == Status::kConverged);
  bool listed = false;  // Ipopt's list of user-set options: "mu_max = 0.001"
  for (const std::string& l : lines)
    listed = listed || (l.find("mu_max") != std::string::npos && l.find("= 0.001") != std::string::npos);
  CHECK(listed);
}

TEST_CASE("direct: a state guess is used, and Ipopt's output goes to the log callback only") {
  const OcpProblem ocp = orbit_raising::make_problem();
  std::vector<StateGuess> guess(1);
  guess[0].tau = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  guess[0].x.resize(4, 11);
  for (int j = 0; j < 11; ++j) {
    const double s = guess[0].tau(j);
    guess[0].x.col(j) << 1.0 + 0.5 * s, 2.5 * s, 0.0, 1.0 - 0.18 * s;
  }
  std::vector<std::string> lines;
  DirectOptions options;
  options.nodes = 15;
  options.mesh_refinement = false;
  options.print_level = 5;
  options.log = [&](LogLevel, const std::string& line) { lines.push_back(line); };
  const DirectResult r = solve_direct(ocp, &guess, options);
  REQUIRE(r.status == Status::kConverged);
  bool saw_exit = false;
  for (const std::string& l : lines) saw_exit |= l.find("EXIT: Optimal Solution Found") != std::string::npos;
  CHECK(saw_exit);
  CHECK(lines.size() > 20);

  lines.clear();
  options.print_level = 0;
  const DirectResult quiet = solve_direct(ocp, &guess, options);
  REQUIRE(quiet.status == Status::kConverged);
  for (const std::string& l : lines) CHECK(l.rfind("direct:", 0) == 0);  // only our own lines
}

TEST_CASE("direct: Ipopt options pass through by name; a refused one is invalid input") {
  DirectOptions options;
  options.mesh_refinement = false;
  SECTION("accepted: a tighter tolerance than the adapter's") {
    options.ipopt_numeric_options["tol"] = 1e-10;
    options.ipopt_integer_options["max_iter"] = 2;  // overrides max_iterations
    const DirectResult r = solve_direct(orbit_raising::make_problem(), nullptr, options);
    CHECK(r.status == Status::kMaxIterations);
    CHECK(r.summary.iterations == 2);
  }
  SECTION("refused: an unknown name") {
    options.ipopt_string_options["no_such_option"] = "yes";
    const DirectResult r = solve_direct(orbit_raising::make_problem(), nullptr, options);
    CHECK(r.status == Status::kInvalidInput);
    CHECK(r.summary.message ==
          "Ipopt refused the option no_such_option = \"yes\" (unknown name, wrong type or out of range)");
  }
}
