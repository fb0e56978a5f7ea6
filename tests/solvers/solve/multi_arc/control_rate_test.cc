// The control-rate phase (libopt/control_rate.h): values and derivatives
// re-indexed from the wrapped statement, against finite differences.
#include <catch2/catch.hpp>

#include "libopt/control_rate.h"
#include "libopt/derivative_check.h"
#include "libopt/phase.h"

using namespace libopt;

namespace {

// Two controls, a running cost and a path constraint, all nonlinear in u.
struct Two {
  int num_states() const { return 2; }
  int num_controls() const { return 2; }
  int num_path_constraints() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& f) const {
    using std::sin;
    f(0) = x(1) * u(0) + p(0) * t;
    f(1) = sin(u(1)) * x(0) - u(0) * u(1);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    return x(0) * u(1) * u(1) + u(0);
  }
  template <class T>
  void path_constraints(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& g) const {
    g(0) = u(0) * x(1) - 1.0;
  }
};

}  // namespace

TEST_CASE("control-rate phase: the control as a state, its rate as the control", "[multi_arc][control_rate]") {
  const auto base = make_phase(Two{});
  for (int c = 0; c < 2; ++c) {
    const auto rate = make_control_rate_phase(base, c, 0.3);
    REQUIRE(rate->num_states() == 3);
    REQUIRE(rate->num_controls() == 2);
    const Eigen::Vector3d x(0.4, -0.7, 1.3);  // x(2) is u_c
    const Eigen::Vector2d w(0.25, -0.6);      // w(c) is du_c/dt
    const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.9);
    PhaseEvaluation e, b;
    rate->evaluate(0.2, x, w, p, DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &e);
    Eigen::Vector2d u = w;
    u(c) = x(2);
    base->evaluate(0.2, x.head(2), u, p, DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &b);
    CHECK((e.f.head(2) - b.f).norm() == 0.0);
    CHECK(e.f(2) == w(c));
    CHECK(e.L == Approx(b.L + 0.3 * w(c) * w(c)).epsilon(1e-15));
    PhaseWeights weights;
    weights.running_cost = 0.7;
    weights.dynamics = Eigen::Vector3d(1.1, -0.4, 2.0);
    weights.path_constraints = Eigen::VectorXd::Constant(1, 0.5);
    const DerivativeCheck check = check_phase_derivatives(*rate, 0.2, x, w, p, weights);
    INFO("control " << c << ": " << check.worst);
    CHECK(check.max_error < 1e-7);
    // kControls: the controls' columns of the kAll evaluation (x, u_c, w, t, p).
    PhaseEvaluation all, ctl;
    rate->evaluate(0.2, x, w, p, DerivativeOrder::kSecond, PhaseVariables::kAll, &weights, &all);
    rate->evaluate(0.2, x, w, p, DerivativeOrder::kSecond, PhaseVariables::kControls, &weights, &ctl);
    CHECK((ctl.df - all.df.middleCols(3, 2)).norm() < 1e-14);
    CHECK((ctl.dL - all.dL.segment(3, 2)).norm() < 1e-14);
    CHECK((ctl.dg - all.dg.middleCols(3, 2)).norm() < 1e-14);
    CHECK((ctl.hessian - all.hessian.block(3, 3, 2, 2)).norm() < 1e-14);
  }
  CHECK_THROWS_WITH(make_control_rate_phase(base, 2, 1.0), Catch::Contains("out of range"));
}
