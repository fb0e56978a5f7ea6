// Minimum-fuel vertical lunar landing with variable mass and free final
// time: off (free fall), then full thrust to touchdown.
//   h' = v, v' = T/m − g, m' = −T/c, 0 ≤ T ≤ T_max, minimise −m(t_f),
//   h(0) = 1000 m, v(0) = −50 m/s, m(0) = 1000 kg; h(t_f) = v(t_f) = 0.
// Data: g = 1.62 m/s² (Moon), T_max = 5000 N, c = 3000 m/s.
// Closed form: with a burn of duration τ at full thrust (ṁ = q = T_max/c,
// a = q/m0), touchdown at rest needs v1 = g τ + c ln(1 − a τ) at ignition,
// reached after a free fall of t1 = (v0 − v1)/g from h1 = h0 + v0 t1 − g t1²/2,
// and h1 + v1 τ − g τ²/2 + c (τ + (1 − a τ)/a ln(1 − a τ)) = 0: one scalar
// root τ (bisection), then t_s = t1, t_f = t1 + τ.
#include <catch2/catch.hpp>

#include <cmath>

#include "libopt/arc_structure.h"
#include "libopt/multi_arc_solve.h"
#include "multi_arc_problems.h"

using namespace libopt;
using namespace multi_arc_test;

namespace {

constexpr double kG = 1.62, kTmax = 5000.0, kC = 3000.0, kH0 = 1000.0, kV0 = -50.0, kM0 = 1000.0;

struct Lander {
  int num_states() const { return 3; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& f) const {
    f(0) = x(1);
    f(1) = u(0) / x(2) - kG;
    f(2) = -u(0) / kC;
  }
};

struct Touchdown {
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
    psi(1) = x(1);
  }
  template <class T>
  T cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return -x(2);
  }
};

OcpProblem lander() {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "descent";
  o.state_scale = Eigen::Vector3d(1000.0, 50.0, 1000.0);
  o.control_lower = Eigen::VectorXd::Constant(1, 0.0);
  o.control_upper = Eigen::VectorXd::Constant(1, kTmax);
  ocp.add_phase(make_phase(Lander{}), o);
  EventOptions s, e;
  s.constraint_scale = Eigen::Vector3d(1000.0, 50.0, 1000.0);
  e.constraint_scale = Eigen::Vector2d(1000.0, 50.0);
  ocp.set_event(0, make_event(FixedState{Eigen::Vector3d(kH0, kV0, kM0), true}), EventTime::fixed(0.0), s);
  ocp.set_event(1, make_event(Touchdown{}), EventTime::free_time(30.0, 1.0, 200.0), e);
  ocp.set_time_scale(10.0);
  ocp.set_cost_scale(10.0);
  return ocp;
}

// (t_s, t_f) of the closed form.
std::pair<double, double> closed_form() {
  const double a = kTmax / kC / kM0;
  auto touchdown_height = [&](double tau) {
    const double v1 = kG * tau + kC * std::log(1.0 - a * tau);
    const double t1 = (kV0 - v1) / kG;
    const double h1 = kH0 + kV0 * t1 - 0.5 * kG * t1 * t1;
    return h1 + v1 * tau - 0.5 * kG * tau * tau + kC * (tau + (1.0 - a * tau) / a * std::log(1.0 - a * tau));
  };
  double lo = 1.0, hi = 60.0;  // h(lo) > 0 (too short a burn crashes... sign checked)
  REQUIRE(touchdown_height(lo) * touchdown_height(hi) < 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (touchdown_height(mid) * touchdown_height(lo) > 0.0 ? lo : hi) = mid;
  }
  const double tau = 0.5 * (lo + hi);
  const double v1 = kG * tau + kC * std::log(1.0 - a * tau);
  const double t1 = (kV0 - v1) / kG;
  return {t1, t1 + tau};
}

}  // namespace

TEST_CASE("multi-arc: minimum-fuel lunar landing, off-on with one switch", "[multi_arc][bang][lunar]") {
  const auto [ts, tf] = closed_form();
  const OcpProblem ocp = lander();
  // The structure from a direct solution of the statement.
  DirectOptions dopt;
  dopt.nodes = 41;
  const DirectResult d = solve_direct(ocp, nullptr, dopt);
  REQUIRE(d.status == Status::kConverged);
  OcpTrajectory dt = to_trajectory(d);
  dt.nu = d.nu_physical;
  const ArcStructure structure = detect_arc_structure(ocp, dt);
  const std::vector<ArcPlan> plans = arc_plans(structure.arcs(), ocp);
  REQUIRE(plans.size() == 1);
  REQUIRE(plans[0].kinds == std::vector<ArcKind>{ArcKind::kLowerBound, ArcKind::kUpperBound});
  CHECK(std::abs(plans[0].switching_times[0] - ts) < 0.5);

  const MultiArcResult r = solve_multi_arc(ocp, plans, to_guess(ocp, dt));
  INFO(r.message);
  REQUIRE(r.indirect.solved);
  CHECK(r.indirect.verification.passed);
  const Eigen::VectorXd& te = r.indirect.trajectory.event_times;
  CHECK(std::abs(te(1) - ts) < 1e-8);
  CHECK(std::abs(te(2) - tf) < 1e-8);
  // Direct re-solve on the structure: switching times NLP variables.
  REQUIRE(r.direct.solved);
  CHECK(std::abs(r.direct.trajectory.event_times(1) - ts) < 1e-5);
  CHECK(std::abs(r.direct.trajectory.event_times(2) - tf) < 1e-5);
  CHECK(r.direct.verification.passed);
  WARN("lunar landing: closed form t_s = " << ts << " t_f = " << tf << "; indirect errors "
                                           << te(1) - ts << ", " << te(2) - tf << "; direct errors "
                                           << r.direct.trajectory.event_times(1) - ts << ", "
                                           << r.direct.trajectory.event_times(2) - tf << "; walls direct "
                                           << r.direct.step.wall_time_s << " s, indirect "
                                           << r.indirect.step.wall_time_s << " s");
}

TEST_CASE("multi-arc: libopt::solve (kAuto, no guess) on the lunar landing takes the multi-arc path",
          "[multi_arc][bang][lunar][solve]") {
  const auto [ts, tf] = closed_form();
  const SolveResult r = solve(lander());
  INFO(r.message << "\n" << r.full_report());
  REQUIRE(r.verified);
  CHECK(r.method == "multi-arc collocation");
  CHECK_THAT(r.message, Catch::Contains("lower [0, 7.68") && Catch::Contains("upper [7.68"));
  REQUIRE(r.arcs.size() == 2);
  CHECK(std::abs(r.arcs[0].t_end - ts) < 1e-8);
  CHECK(std::abs(r.trajectory.event_times(1) - tf) < 1e-8);
  CHECK(r.verification.find("switching_sign"));
  // The merged trajectory: off, then full thrust, in the one stated phase.
  REQUIRE(r.trajectory.phases.size() == 1);
  CHECK(r.trajectory.phases[0].u(0, 0) == 0.0);
  CHECK(r.trajectory.phases[0].u(0, r.trajectory.phases[0].u.cols() - 1) == kTmax);
  bool has_step = false, has_direct = false;
  for (const SolveStep& s : r.steps) {
    has_step = has_step || s.method == "collocation (multi-arc)";
    if (s.method.rfind("direct (multi-arc", 0) == 0) {
      // Its time split, as every direct step reports it.
      has_direct = true;
      CHECK(s.evaluation_time_s > 0.0);
      CHECK(s.ipopt_time_s > 0.0);
      CHECK(s.evaluation_time_s + s.ipopt_time_s + s.mesh_time_s <= s.wall_time_s);
    }
  }
  CHECK(has_step);
  CHECK(has_direct);
  WARN("solve() lunar landing: errors t_s " << r.arcs[0].t_end - ts << ", t_f " << r.trajectory.event_times(1) - tf
                                            << "; wall " << r.wall_time_s << " s");
}
