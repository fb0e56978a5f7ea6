// libopt::verify on solutions it must pass and perturbations it must fail.
#include <catch2/catch.hpp>

#include <cmath>

#include "double_integrator.h"
#include "libopt/solve.h"
#include "textbook_problems.h"

using namespace libopt;
using namespace libopt::testing;

namespace {

// Double integrator, min ½∫u², from rest to (1, 0) at t = 2 through
// x1(1) = 0.8 at the fixed interior time t = 1.
OcpProblem two_phase_interior_point() {
  OcpProblem ocp;
  PhaseOptions first, second;
  first.name = "first";
  second.name = "second";
  ocp.add_phase(make_phase(DoubleIntegrator{}), first);
  ocp.add_phase(make_phase(DoubleIntegrator{}), second);
  ocp.set_event(0, make_event(StartAtRest{}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(InteriorPoint{0.8}), EventTime::fixed(1.0));
  ocp.set_event(2, make_event(ReachState{Eigen::Vector2d(1.0, 0.0)}), EventTime::fixed(2.0));
  return ocp;
}

const VerificationCheck& check(const Verification& v, const std::string& name) {
  const VerificationCheck* c = v.find(name);
  INFO("no check named " << name);
  REQUIRE(c != nullptr);
  return *c;
}

}  // namespace

TEST_CASE("verify: fixed interior time, H a different non-zero constant per phase", "[verify]") {
  const OcpProblem p = two_phase_interior_point();
  SolveOptions o;
  o.method = SolveMethod::kDirectThenCollocation;
  const SolveResult r = solve(p, o);
  INFO(r.full_report());
  REQUIRE(r.verified);
  const auto& H0 = r.trajectory.phases[0].H;
  const auto& H1 = r.trajectory.phases[1].H;
  // Non-zero, constant in each phase, and different between the phases.
  CHECK(std::abs(H0(0)) > 1e-2);
  CHECK(std::abs(H1(0)) > 1e-2);
  CHECK(std::abs(H0(0) - H1(0)) > 1e-2);
  CHECK(check(r.verification, "hamiltonian_spread").value < 1e-9);
  CHECK(r.verification.find("transversality") == nullptr);  // no free event time

  SECTION("a Hamiltonian that is not constant in a phase fails") {
    OcpTrajectory t = r.trajectory;
    const Eigen::Index mid = t.phases[1].H.size() / 2;
    t.phases[1].H(mid) += 1e-4;
    const Verification v = verify(p, t);
    CHECK_FALSE(v.passed);
    CHECK_FALSE(check(v, "hamiltonian_spread").passed);
  }
  SECTION("a perturbed control fails the re-simulation") {
    OcpTrajectory t = r.trajectory;
    t.phases[0].u.array() += 1e-2;
    const Verification v = verify(p, t);
    CHECK_FALSE(v.passed);
    const VerificationCheck& c = check(v, "resimulation");
    CHECK_FALSE(c.passed);
    // A constant control error δu over the first phase gives δx1 = δu/2 and
    // δx2 = δu at t = 1, carried through the interface: δx1(2) = δu/2 + δu.
    CHECK(c.value == Approx(1.5e-2).epsilon(1e-6));
  }
  SECTION("a state off its event constraint fails the event residual") {
    OcpTrajectory t = r.trajectory;
    t.phases[0].x(0, t.phases[0].x.cols() - 1) += 1e-6;
    const Verification v = verify(p, t);
    CHECK_FALSE(check(v, "event_residual").passed);
    CHECK(check(v, "event_residual").value == Approx(1e-6).epsilon(1e-6));
  }
}

namespace {

// The double integrator with a path constraint x2 ≤ v_max: active for a
// small v_max, inactive for a large one.
struct SpeedLimit {
  double v_max = 1.0;
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  int num_path_constraints() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& dx) const {
    DoubleIntegrator{}.dynamics(t, x, u, p, dx);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
  template <class T>
  void path_constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& g) const {
    g(0) = x(1) - v_max;
  }
};

OcpProblem speed_limited(double v_max) {
  OcpProblem ocp;
  ocp.add_phase(make_phase(SpeedLimit{v_max}));
  ocp.set_event(0, make_event(StartAtRest{}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(ReachState{Eigen::Vector2d(1.0, 0.0)}), EventTime::fixed(1.0));
  return ocp;
}

}  // namespace

TEST_CASE("solve: the indirect path reports a path constraint it does not enforce", "[solve]") {
  SolveOptions o;
  o.method = SolveMethod::kCollocation;
  SECTION("active: the indirect solution violates it and is not verified") {
    // Unconstrained optimum: x2 = 6t(1 − t) peaks at 1.5 > 1.2.
    const SolveResult r = solve(speed_limited(1.2), o, nullptr);
    INFO(r.full_report());
    CHECK(r.status != Status::kConverged);
    CHECK_FALSE(r.verified);
    if (r.method == "collocation") {
      CHECK(r.message.find("not enforced by the indirect path") != std::string::npos);
      CHECK_FALSE(check(r.verification, "path_constraints").passed);
      CHECK(check(r.verification, "path_constraints").value == Approx(0.3).epsilon(1e-6));
    }
  }
  SECTION("kAuto prefers the direct solution that honours it") {
    const SolveResult r = solve(speed_limited(1.2));
    INFO(r.full_report());
    CHECK(r.method == "direct");
    CHECK(check(r.verification, "path_constraints").value <= 1e-6);
    // The constrained arc's corners (u jumps there) are not resolved by
    // the mesh yet, so the open-loop re-simulation misses by about 1e-3.
    CHECK(check(r.verification, "resimulated_path_constraints").passed);
  }
  SECTION("inactive: the indirect solution satisfies it and is verified") {
    const SolveResult r = solve(speed_limited(2.0));
    INFO(r.full_report());
    REQUIRE(r.verified);
    CHECK(r.method == "collocation");
    CHECK(r.message.find("satisfied by the solution") != std::string::npos);
    CHECK(r.objective == Approx(6.0).epsilon(1e-8));  // ∫(6 − 12t)²/2 = 6
  }
}
