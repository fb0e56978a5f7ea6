// The control solve of the indirect path (IndirectMpbvp::solve_control):
// bang controls, a Hamiltonian independent of a control, regular minima,
// active bounds, the circle search of angle controls and the curvature test.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "scalar_phases.h"

using namespace libopt;

namespace {

// x' = u, L = ½ w (u − c)²: u* = c − λ/w (physical λ).
struct Quadratic {
  double w = 1.0, c = 0.0;
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * w * (u(0) - c) * (u(0) - c);
  }
};

// x1' = u1, x2' = u2, L = ½ u1² + κ u1 u2: affine in u2, coupled to u1.
struct Mixed {
  double kappa = 0.0;
  int num_states() const { return 2; }
  int num_controls() const { return 2; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0);
    dx(1) = u(1);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0) + kappa * u(0) * u(1);
  }
};

// Unit-speed heading: x' = cos θ, y' = sin θ, H = λ_x cos θ + λ_y sin θ,
// minimised at θ* with (cos θ*, sin θ*) = −λ/|λ|, maximised opposite.
struct Heading {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::cos;
    using std::sin;
    dx(0) = cos(u(0));
    dx(1) = sin(u(0));
  }
};

// Fixes the first state at the start; the end is free.
struct Start {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
  }
};
struct End {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - 1.0;
  }
};

template <class P>
OcpProblem one_phase(P phase, PhaseOptions options = {}, double T = 1.0, double J = 1.0) {
  OcpProblem ocp;
  ocp.add_phase(make_phase(phase), options);
  ocp.set_event(0, make_event(Start{}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(End{}), EventTime::fixed(1.0));
  ocp.set_time_scale(T);
  ocp.set_cost_scale(J);
  return ocp;
}

PhaseOptions box(Eigen::VectorXd lo, Eigen::VectorXd hi) {
  PhaseOptions o;
  o.control_lower = std::move(lo);
  o.control_upper = std::move(hi);
  return o;
}

PhaseOptions box1(double lo, double hi) { return box(Eigen::VectorXd::Constant(1, lo), Eigen::VectorXd::Constant(1, hi)); }

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

}  // namespace

TEST_CASE("control solve: an affine Hamiltonian puts the control on the bound the switching function picks",
          "[control]") {
  const IndirectMpbvp bvp(one_phase(testing::Integrator{}, box1(0.0, 3.5)));
  const Eigen::VectorXd x = vec({0.2});
  SECTION("H_u > 0: lower bound") {
    const ControlSolution c = bvp.solve_control(0, 0.3, x, vec({0.01}));
    INFO(c.error);
    REQUIRE(c.ok);
    CHECK(c.status == ControlStatus::kSolved);
    CHECK(c.u(0) == 0.0);
    CHECK(c.H == 0.0);
    CHECK(c.at_bound[0]);
    // One move to the bound, one iteration to see it is active (was 40
    // gradient steps of 0.01 ending at u = 1.35).
    CHECK(c.iterations <= 2);
  }
  SECTION("H_u < 0: upper bound") {
    const ControlSolution c = bvp.solve_control(0, 0.3, x, vec({-0.01}));
    INFO(c.error);
    REQUIRE(c.ok);
    CHECK(c.u(0) == 3.5);
    CHECK(c.H == Approx(-0.035).epsilon(1e-15));
    CHECK(c.at_bound[0]);
    CHECK(c.iterations <= 2);
  }
  SECTION("a switching function at roundoff level still decides") {
    const ControlSolution c = bvp.solve_control(0, 0.3, x, vec({-1e-13}));
    REQUIRE(c.ok);
    CHECK(c.u(0) == 3.5);
  }
}

TEST_CASE("control solve: a Hamiltonian independent of a control is reported, not iterated",
          "[control]") {
  const Eigen::VectorXd x = vec({0.2}), zero = vec({0.0});
  SECTION("bounded control") {
    const IndirectMpbvp bvp(one_phase(testing::Integrator{}, box1(0.0, 3.5)));
    const ControlSolution c = bvp.solve_control(0, 0.3, x, zero);
    CHECK_FALSE(c.ok);
    CHECK(c.status == ControlStatus::kIndependent);
    CHECK(to_string(c.status) == "independent");
    CHECK(c.control == 0);
    CHECK_THAT(c.error, Catch::Contains("does not depend on control 'u0'") &&
                            Catch::Contains("at both bounds") && Catch::Contains("costate guess"));
    CHECK(c.u(0) == 1.75);  // the start point, kept
    CHECK(c.iterations == 1);
    // The MPBVP right-hand side fails with the same message.
    Eigen::VectorXd F;
    std::string error;
    CHECK_FALSE(bvp.rhs(0, 0.5, vec({0.2, 0.0}), Eigen::VectorXd(), F, nullptr, nullptr, &error));
    CHECK_THAT(error, Catch::Contains("does not depend on control"));
  }
  SECTION("unbounded control") {
    const IndirectMpbvp bvp(one_phase(testing::Integrator{}));
    const ControlSolution c = bvp.solve_control(0, 0.3, x, zero);
    CHECK(c.status == ControlStatus::kIndependent);
    CHECK_THAT(c.error, Catch::Contains("u +/- max(1, |u|)"));
    CHECK(c.iterations == 1);
  }
}

TEST_CASE("control solve: an affine Hamiltonian in an unbounded control has no minimum",
          "[control]") {
  const IndirectMpbvp bvp(one_phase(testing::Integrator{}));
  const ControlSolution c = bvp.solve_control(0, 0.3, vec({0.2}), vec({0.5}));
  CHECK_FALSE(c.ok);
  CHECK(c.status == ControlStatus::kUnbounded);
  CHECK_THAT(c.error, Catch::Contains("affine in control 'u0'") && Catch::Contains("no lower bound"));
}

TEST_CASE("control solve: regular quadratic, interior minimum exact in scaled variables",
          "[control]") {
  // T = 2, D = 4, J = 0.5: H̃ = (T/J) ½ w (u − c)² + λ̃ (T/D) u, so
  // u* = c − λ̃ J / (D w) and H̃_uu = T w / J.
  PhaseOptions o = box1(-10.0, 10.0);
  o.state_scale = vec({4.0});
  const double w = 3.0, cc = 0.7, T = 2.0, J = 0.5, D = 4.0;
  const IndirectMpbvp bvp(one_phase(Quadratic{w, cc}, o, T, J));
  const double lambda = -0.9;
  const ControlSolution c = bvp.solve_control(0, 0.1, vec({0.3}), vec({lambda}));
  INFO(c.error);
  REQUIRE(c.ok);
  CHECK(c.u(0) == Approx(cc - lambda * J / (D * w)).epsilon(1e-15));
  CHECK(c.Huu(0, 0) == Approx(T * w / J).epsilon(1e-15));
  CHECK_FALSE(c.at_bound[0]);
  CHECK(c.iterations <= 3);
}

TEST_CASE("control solve: active bounds on a quadratic", "[control]") {
  const IndirectMpbvp bvp(one_phase(Quadratic{1.0, 0.5}, box1(-1.0, 1.0)));
  // u* = 0.5 − λ: 2.5 → upper bound 1, −1.5 → lower bound −1.
  ControlSolution c = bvp.solve_control(0, 0.1, vec({0.3}), vec({-2.0}));
  REQUIRE(c.ok);
  CHECK(c.u(0) == 1.0);
  CHECK(c.at_bound[0]);
  c = bvp.solve_control(0, 0.1, vec({0.3}), vec({2.0}));
  REQUIRE(c.ok);
  CHECK(c.u(0) == -1.0);
  CHECK(c.at_bound[0]);
}

TEST_CASE("control solve: a concave Hamiltonian on a box takes the lower end", "[control]") {
  // H = −½ u² + λ u on [−1, 2] with λ = 0.3: H(−1) = −0.8, H(2) = −1.4.
  const IndirectMpbvp bvp(one_phase(Quadratic{-1.0, 0.0}, box1(-1.0, 2.0)));
  const ControlSolution c = bvp.solve_control(0, 0.1, vec({0.3}), vec({0.3}));
  INFO(c.error);
  REQUIRE(c.ok);
  CHECK(c.u(0) == 2.0);
  CHECK(c.H == Approx(-1.4).epsilon(1e-15));
}

TEST_CASE("control solve: a bang control coupled to a regular one", "[control]") {
  // H = ½ u1² + κ u1 u2 + λ1 u1 + λ2 u2, u1 ∈ [−1, 1], u2 ∈ [0, 2]. For u2
  // at b the best u1 is −(λ1 + κ b): b = 0 gives H = −0.045, b = 2 gives
  // u1 = −0.7 and H = −0.645, the minimum.
  const IndirectMpbvp bvp(one_phase(Mixed{0.2}, box(vec({-1.0, 0.0}), vec({1.0, 2.0}))));
  const Eigen::VectorXd lambda = vec({0.3, -0.2});
  const ControlSolution c = bvp.solve_control(0, 0.1, vec({0.0, 0.0}), lambda);
  INFO(c.error);
  REQUIRE(c.ok);
  CHECK(c.u(0) == Approx(-0.7).epsilon(1e-15));
  CHECK(c.u(1) == 2.0);
  CHECK_FALSE(c.at_bound[0]);
  CHECK(c.at_bound[1]);
  CHECK(c.H == Approx(-0.645).epsilon(1e-14));
}

TEST_CASE("control solve: du*/d(x, lambda) is zero on bang controls, the implicit-function one on regular ones",
          "[control]") {
  SECTION("single bang control") {
    const IndirectMpbvp bvp(one_phase(testing::Integrator{}, box1(0.0, 3.5)));
    MpbvpSolution at;
    at.phases.push_back({vec({0.0, 0.5, 1.0}), Eigen::MatrixXd(2, 3)});
    at.phases[0].y << 0.0, 0.4, 0.9, 0.01, -0.02, 0.03;
    at.parameters = Eigen::VectorXd::Zero(bvp.num_parameters());
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.entries > 0);
    CHECK(check.max_error < 1e-8);
    Eigen::VectorXd F;
    Eigen::MatrixXd Jy, Jp;
    REQUIRE(bvp.rhs(0, 0.5, at.phases[0].y.col(1), at.parameters, F, &Jy, &Jp, nullptr));
    CHECK(F(0) == 3.5);
    CHECK(Jy.norm() == 0.0);
  }
  SECTION("bang control coupled to a regular one") {
    const IndirectMpbvp bvp(one_phase(Mixed{0.2}, box(vec({-1.0, 0.0}), vec({1.0, 2.0}))));
    MpbvpSolution at;
    at.phases.push_back({vec({0.0, 0.5, 1.0}), Eigen::MatrixXd(4, 3)});
    at.phases[0].y << 0.0, 0.3, 0.6, 0.1, 0.2, 0.3, 0.3, 0.2, 0.1, -0.2, -0.3, 0.4;
    at.parameters = Eigen::VectorXd::Zero(bvp.num_parameters());
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.max_error < 1e-7);
    // u1 = −(λ1 + κ u2) regular: ∂x1'/∂λ1 = −1; u2 at its bound: no dependence.
    Eigen::VectorXd F;
    Eigen::MatrixXd Jy, Jp;
    REQUIRE(bvp.rhs(0, 0.5, at.phases[0].y.col(1), at.parameters, F, &Jy, &Jp, nullptr));
    CHECK(Jy(0, 2) == Approx(-1.0).epsilon(1e-14));
    CHECK(Jy.row(1).norm() == 0.0);
  }
}

TEST_CASE("control solve: an angle control started near the maximum is found on the circle",
          "[control]") {
  // The neutral start θ = 0 is 1e-6 from the maximum of H: gradient steps
  // from there need many iterations, more than the 6 allowed here.
  const Eigen::VectorXd x = vec({0.0, 0.0}), lambda = vec({1.0, 1e-6});
  IndirectOptions few;
  few.control.max_iterations = 6;
  PhaseOptions angle;
  angle.angle_controls = {true};
  const IndirectMpbvp with_circle(one_phase(Heading{}, angle), few);
  const ControlSolution c = with_circle.solve_control(0, 0.1, x, lambda);
  INFO(c.error);
  REQUIRE(c.ok);
  const double norm = lambda.norm();
  CHECK(std::cos(c.u(0)) == Approx(-lambda(0) / norm).epsilon(1e-14));
  CHECK(std::sin(c.u(0)) == Approx(-lambda(1) / norm).margin(1e-14));
  CHECK(c.H == Approx(-norm).epsilon(1e-14));
  CHECK(c.Huu(0, 0) == Approx(norm).epsilon(1e-12));

  const IndirectMpbvp without(one_phase(Heading{}), few);
  const ControlSolution d = without.solve_control(0, 0.1, x, lambda);
  CHECK_FALSE(d.ok);
  CHECK(d.status == ControlStatus::kNotConverged);
}

TEST_CASE("control solve: curvature below min_curvature is rejected", "[control]") {
  // H = ½ ε u² + λ u: a minimum at −λ/ε, but with curvature ε = 1e-3.
  const Eigen::VectorXd x = vec({0.0}), lambda = vec({0.2});
  const IndirectMpbvp lenient(one_phase(Quadratic{1e-3, 0.0}));
  const ControlSolution a = lenient.solve_control(0, 0.1, x, lambda);
  INFO(a.error);
  REQUIRE(a.ok);
  CHECK(a.u(0) == Approx(-200.0).epsilon(1e-14));

  IndirectOptions strict;
  strict.control.min_curvature = 1e-2;
  const IndirectMpbvp picky(one_phase(Quadratic{1e-3, 0.0}), strict);
  const ControlSolution b = picky.solve_control(0, 0.1, x, lambda);
  CHECK_FALSE(b.ok);
  CHECK(b.status == ControlStatus::kNotMinimum);
  CHECK_THAT(b.error, Catch::Contains("not positive definite") && Catch::Contains("0.001"));
  CHECK(b.u(0) == Approx(-200.0).epsilon(1e-14));
}
