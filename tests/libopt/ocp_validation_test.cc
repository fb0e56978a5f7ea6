// Bad problem statements give clear errors, never crashes.
#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/ocp.h"

using namespace libopt;

namespace {

struct Integrator {
  int n = 1;
  int num_states() const { return n; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    for (int i = 0; i < n; ++i) dx(i) = u(0) + 0.0 * x(i);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0);
  }
};

struct Fix {
  int count = 1;
  int num_constraints() const { return count; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    const Vec<T>& x = xp.size() ? xp : xm;
    for (int i = 0; i < count; ++i) psi(i) = x(i % x.size());
  }
};

OcpProblem one_phase(int constraints_at_end = 1) {
  OcpProblem ocp;
  ocp.add_phase(make_phase(Integrator{}));
  ocp.set_event(0, make_event(Fix{1}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(Fix{constraints_at_end}), EventTime::fixed(1.0));
  return ocp;
}

}  // namespace

TEST_CASE("a problem without all its events is rejected with the event named") {
  OcpProblem ocp;
  ocp.add_phase(make_phase(Integrator{}));
  ocp.set_event(0, make_event(Fix{1}), EventTime::fixed(0.0));
  CHECK(ocp.validate() == "event 1 (end): not set (call set_event)");
  CHECK_THROWS_WITH(IndirectMpbvp(ocp), Catch::Contains("event 1 (end): not set"));
}

TEST_CASE("dimension mismatches in the statement are rejected") {
  SECTION("wrong state-scale size") {
    OcpProblem ocp;
    PhaseOptions po;
    po.state_scale = Eigen::Vector2d(1, 1);
    ocp.add_phase(make_phase(Integrator{}), po);
    ocp.set_event(0, make_event(Fix{1}), EventTime::fixed(0.0));
    ocp.set_event(1, make_event(Fix{1}), EventTime::fixed(1.0));
    CHECK_THAT(ocp.validate(), Catch::Contains("state_scale must have 1 positive entries"));
  }
  SECTION("control bounds of the wrong size or not ordered") {
    OcpProblem ocp;
    PhaseOptions po;
    po.control_lower = Eigen::VectorXd::Constant(1, 2.0);
    po.control_upper = Eigen::VectorXd::Constant(1, 1.0);
    ocp.add_phase(make_phase(Integrator{}), po);
    ocp.set_event(0, make_event(Fix{1}), EventTime::fixed(0.0));
    ocp.set_event(1, make_event(Fix{1}), EventTime::fixed(1.0));
    CHECK_THAT(ocp.validate(), Catch::Contains("control bounds of component 0 are NaN or not ordered"));
  }
  SECTION("no AD limit on the size of a phase (the indirect path has one)") {
    OcpProblem ocp;
    ocp.add_phase(make_phase(Integrator{kMaxPhaseVariables}));
    ocp.set_event(0, make_event(Fix{1}), EventTime::fixed(0.0));
    ocp.set_event(1, make_event(Fix{1}), EventTime::fixed(1.0));
    CHECK(ocp.validate().empty());
    CHECK_THROWS_WITH(IndirectMpbvp(ocp), Catch::Contains("the indirect path holds at most"));
  }
  SECTION("event times out of order") {
    OcpProblem ocp = one_phase();
    ocp.set_event(1, make_event(Fix{1}), EventTime::fixed(-1.0));
    CHECK_THAT(ocp.validate(), Catch::Contains("precedes the previous event"));
  }
  SECTION("event index out of range") {
    OcpProblem ocp = one_phase();
    CHECK_THROWS_WITH(ocp.set_event(5, make_event(Fix{1}), EventTime::fixed(2.0)),
                      Catch::Contains("event index 5 outside 0..1"));
  }
  SECTION("guess of the wrong shape") {
    IndirectMpbvp bvp(one_phase());
    PhaseGuess g;
    g.tau = Eigen::VectorXd::LinSpaced(3, 0, 1);
    g.x = Eigen::MatrixXd::Zero(2, 3);
    CHECK_THROWS_WITH(bvp.make_guess({g}), Catch::Contains("x must be 1 x tau.size()"));
  }
}
