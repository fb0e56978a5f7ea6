// Arc-structure detection (libopt/arc_structure.h) on synthetic
// trajectories: bang–bang with one switch, bang–singular–bang with and
// without ringing on the singular arc, and regular interior controls.
#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "libopt/arc_structure.h"
#include "scalar_phases.h"

using namespace libopt;

namespace {

// x1' = x2, x2' = u, L = ½ x1²: the classic problem with a singular arc.
struct SingularDoubleIntegrator {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = x(1);
    dx(1) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return 0.5 * x(0) * x(0);
  }
};

template <int N>
struct Free {
  int num_constraints() const { return 0; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>&, const Vec<T>&, Vec<T>&) const {}
};

template <class P>
OcpProblem problem(P phase, double lo, double hi, double t_end, double T = 1.0, double J = 1.0,
                   double D = 1.0) {
  OcpProblem ocp;
  PhaseOptions o;
  o.name = "burn";
  o.control_names = {"thrust"};
  o.control_lower = Eigen::VectorXd::Constant(1, lo);
  o.control_upper = Eigen::VectorXd::Constant(1, hi);
  o.state_scale = Eigen::VectorXd::Constant(phase.num_states(), D);
  ocp.add_phase(make_phase(phase), o);
  ocp.set_event(0, make_event(Free<0>{}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(Free<1>{}), EventTime::fixed(t_end));
  ocp.set_time_scale(T);
  ocp.set_cost_scale(J);
  return ocp;
}

OcpTrajectory one_phase(const Eigen::VectorXd& t, const Eigen::VectorXd& u, int states,
                        const Eigen::MatrixXd& lambda) {
  OcpTrajectory tr;
  PhaseTrajectory p;
  p.t = t;
  p.u = u.transpose();
  p.x = Eigen::MatrixXd::Zero(states, t.size());
  for (Eigen::Index j = 0; j < t.size(); ++j) p.x(0, j) = 0.3 * t(j);
  p.lambda = lambda;
  tr.phases.push_back(p);
  tr.event_times = Eigen::Vector2d(t(0), t(t.size() - 1));
  return tr;
}

// 41 points on [0, 0.2]: Δt = 0.005.
const Eigen::VectorXd kMesh = Eigen::VectorXd::LinSpaced(41, 0.0, 0.2);
constexpr double kDt = 0.005;

}  // namespace

TEST_CASE("arcs: bang–bang with one switch, at the zero of the switching function",
          "[arcs]") {
  // Scaled problem (T = 2, D = 4, J = 0.5): H̃_u = λ T / J, the sign of λ.
  const OcpProblem ocp = problem(testing::Integrator{}, 0.0, 3.5, 0.2, 2.0, 0.5, 4.0);
  const double ts = 0.1234;
  Eigen::VectorXd u(41);
  Eigen::MatrixXd lambda(1, 41);
  for (int j = 0; j < 41; ++j) {
    u(j) = kMesh(j) < ts ? 3.5 : 0.0;
    lambda(0, j) = kMesh(j) - ts;
  }
  SECTION("with costates: exact for a linear switching function") {
    const ArcStructure s = detect_arc_structure(ocp, one_phase(kMesh, u, 1, lambda));
    REQUIRE(s.controls.size() == 1);
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.arcs.size() == 2);
    CHECK(c.arcs[0].arc.kind == ArcKind::kUpperBound);
    CHECK(c.arcs[1].arc.kind == ArcKind::kLowerBound);
    REQUIRE(c.switching_times.size() == 1);
    CHECK(c.switching_times[0] == Approx(ts).epsilon(1e-12));
    CHECK(c.arcs[0].arc.t_end == c.switching_times[0]);
    CHECK(c.arcs[1].arc.t_begin == c.switching_times[0]);
    CHECK(c.arcs[1].arc.t_end == 0.2);
    CHECK(c.arcs[0].last_point == 24);
    CHECK(c.description == "upper [0, 0.1234] – lower [0.1234, 0.2]");
    CHECK(s.description == "phase 0 (burn), control thrust: upper [0, 0.1234] – lower [0.1234, 0.2]");
    CHECK_FALSE(s.ringing);
    CHECK(s.used_costates);
    CHECK(s.arcs().size() == 2);
  }
  SECTION("without costates: the control's crossing of the middle of its bounds") {
    const ArcStructure s = detect_arc_structure(ocp, one_phase(kMesh, u, 1, Eigen::MatrixXd()));
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.switching_times.size() == 1);
    CHECK(c.switching_times[0] == Approx(0.1225).epsilon(1e-12));
    CHECK(std::abs(c.switching_times[0] - ts) <= kDt / 2);
    CHECK_FALSE(s.used_costates);
  }
  SECTION("a transition point on the jump is part of the switch, not an arc") {
    u(25) = 1.0;  // t = 0.125, between the bounds
    const ArcStructure with = detect_arc_structure(ocp, one_phase(kMesh, u, 1, lambda));
    REQUIRE(with.controls[0].arcs.size() == 2);
    CHECK(with.controls[0].switching_times[0] == Approx(ts).epsilon(1e-12));
    const ArcStructure without = detect_arc_structure(ocp, one_phase(kMesh, u, 1, Eigen::MatrixXd()));
    REQUIRE(without.controls[0].arcs.size() == 2);
    // Crossing of 1.75 between u(0.120) = 3.5 and u(0.125) = 1.
    CHECK(without.controls[0].switching_times[0] == Approx(0.1235).epsilon(1e-12));
  }
}

TEST_CASE("arcs: bang–singular–bang, with and without ringing on the singular arc", "[arcs]") {
  const OcpProblem ocp = problem(SingularDoubleIntegrator{}, -1.0, 1.0, 0.2);
  // Upper bound up to t = 0.02 (points 0–4), singular on t ∈ [0.025, 0.075]
  // (points 5–15), lower bound from t = 0.08: the switches lie in
  // (0.02, 0.025) and (0.075, 0.08), estimated at the middle of each gap.
  Eigen::VectorXd u(41);
  for (int j = 0; j < 41; ++j) u(j) = j <= 4 ? 1.0 : j <= 15 ? 0.3 : -1.0;
  const Eigen::MatrixXd lambda = Eigen::MatrixXd::Constant(2, 41, -0.4);
  SECTION("smooth singular arc") {
    const ArcStructure s = detect_arc_structure(ocp, one_phase(kMesh, u, 2, lambda));
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.arcs.size() == 3);
    CHECK(c.arcs[0].arc.kind == ArcKind::kUpperBound);
    CHECK(c.arcs[1].arc.kind == ArcKind::kSingular);
    CHECK(c.arcs[2].arc.kind == ArcKind::kLowerBound);
    CHECK(c.arcs[1].max_abs_curvature == 0.0);
    REQUIRE(c.switching_times.size() == 2);
    CHECK(c.switching_times[0] == Approx(0.0225).epsilon(1e-12));
    CHECK(c.switching_times[1] == Approx(0.0775).epsilon(1e-12));
    CHECK(std::abs(c.switching_times[0] - 0.022) <= kDt / 2);
    CHECK(c.description == "upper [0, 0.0225] – singular [0.0225, 0.0775] – lower [0.0775, 0.2]");
    CHECK_FALSE(c.ringing);
  }
  SECTION("ringing singular arc: u = 0.3 ± 0.05 alternating") {
    for (int j = 5; j <= 15; ++j) u(j) = 0.3 + 0.05 * (j % 2 ? 1.0 : -1.0);
    const ArcStructure s = detect_arc_structure(ocp, one_phase(kMesh, u, 2, lambda));
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.arcs.size() == 3);
    CHECK(c.arcs[1].arc.kind == ArcKind::kSingular);
    CHECK(c.arcs[1].ringing);
    CHECK(c.arcs[1].reversals == 9);  // every interior point of the arc
    CHECK(c.arcs[1].ringing_amplitude == Approx(0.05).epsilon(1e-12));
    CHECK_FALSE(c.arcs[0].ringing);
    CHECK(s.ringing);
    CHECK(s.ringing_amplitude == Approx(0.05).epsilon(1e-12));
    CHECK(c.description ==
          "upper [0, 0.0225] – singular [0.0225, 0.0775] – lower [0.0775, 0.2]; ringing on "
          "singular [0.0225, 0.0775] (amplitude 0.05)");
    // Below the threshold it is not ringing.
    ArcStructureOptions coarse;
    coarse.ringing_tolerance = 0.1;  // 0.2 in control units: above the steps of 0.1
    CHECK_FALSE(detect_arc_structure(ocp, one_phase(kMesh, u, 2, lambda), coarse).ringing);
  }
  SECTION("without costates: singular because L and f are affine in u") {
    const ArcStructure s = detect_arc_structure(ocp, one_phase(kMesh, u, 2, Eigen::MatrixXd()));
    REQUIRE(s.controls[0].arcs.size() == 3);
    CHECK(s.controls[0].arcs[1].arc.kind == ArcKind::kSingular);
  }
}

TEST_CASE("arcs: regular interior controls", "[arcs]") {
  SECTION("a smooth interior control is one regular arc") {
    const OcpProblem ocp = problem(testing::EnergyIntegrator{}, -1.0, 1.0, 1.0, 2.0, 0.5);
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(51, 0.0, 1.0);
    Eigen::VectorXd u(51);
    for (int j = 0; j < 51; ++j) u(j) = 0.5 * std::sin(2.0 * M_PI * t(j));
    const Eigen::MatrixXd lambda = -u.transpose();
    const ArcStructure s = detect_arc_structure(ocp, one_phase(t, u, 1, lambda));
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.arcs.size() == 1);
    CHECK(c.arcs[0].arc.kind == ArcKind::kInterior);
    CHECK(c.arcs[0].arc.t_begin == 0.0);
    CHECK(c.arcs[0].arc.t_end == 1.0);
    CHECK(c.arcs[0].max_abs_curvature == Approx(2.0 / 0.5).epsilon(1e-14));  // H̃_uu = T/J
    CHECK_FALSE(c.ringing);
    CHECK(c.description == "interior [0, 1]");
  }
  SECTION("a regular control reaching its bound: the junction by extrapolation") {
    const OcpProblem ocp = problem(testing::EnergyIntegrator{}, -1.0, 1.0, 1.0);
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
    Eigen::VectorXd u(11);
    for (int j = 0; j < 11; ++j) u(j) = std::min(1.5 * t(j), 1.0);
    const ArcStructure s = detect_arc_structure(ocp, one_phase(t, u, 1, Eigen::MatrixXd::Zero(1, 11)));
    const ControlArcs& c = s.controls[0];
    REQUIRE(c.arcs.size() == 2);
    CHECK(c.arcs[0].arc.kind == ArcKind::kInterior);
    CHECK(c.arcs[1].arc.kind == ArcKind::kUpperBound);
    CHECK(c.switching_times[0] == Approx(2.0 / 3.0).epsilon(1e-12));
  }
}

TEST_CASE("arcs: a trajectory that does not fit the problem is refused", "[arcs]") {
  const OcpProblem ocp = problem(testing::EnergyIntegrator{}, -1.0, 1.0, 1.0);
  OcpTrajectory tr = one_phase(Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::Vector3d(0, 0, 0), 1,
                               Eigen::MatrixXd());
  tr.phases[0].u.resize(2, 3);
  tr.phases[0].u.setZero();
  CHECK_THROWS_WITH(detect_arc_structure(ocp, tr), Catch::Contains("u must be 1 x t.size()"));
  tr.phases.clear();
  CHECK_THROWS_WITH(detect_arc_structure(ocp, tr), Catch::Contains("0 phases"));
}
