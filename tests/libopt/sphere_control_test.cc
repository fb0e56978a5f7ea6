// The indirect path's control solve on unit-norm control groups
// (PhaseOptions::unit_vector_controls): the closed form −b/|b| where H̃ is
// affine in the group, a curved Hamiltonian against a brute-force
// minimisation over the circle, the MPBVP's exact derivatives (implicit
// function theorem on the sphere) against finite differences, and the
// validation of bad group declarations.
#include <cmath>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"

using namespace libopt;

namespace {

// x' = M(x, t) u with a 3-D unit vector u: H̃ = b̃ᵀu, b̃ = M̃ᵀ λ̃ (affine).
struct Affine3 {
  int num_states() const { return 3; }
  int num_controls() const { return 3; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::sin;
    dx(0) = u(0) + 0.5 * x(1) * u(1);
    dx(1) = u(1) * (1.0 + 0.2 * x(0) * x(0)) - 0.4 * u(2);
    dx(2) = u(2) - 0.3 * x(2) * u(0) + 0.1 * t + sin(x(0));
  }
};

// A 2-D unit vector with a running cost quadratic in it (not convex):
// L = ½ uᵀWu + κ x0 u0 u1, x0' = u0 (1 + 0.3 x1), x1' = u1 + 0.2 x0 u0.
struct Curved2 {
  double kappa = 0.4;
  int num_states() const { return 2; }
  int num_controls() const { return 2; }
  template <class T>
  void dynamics(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0) * (1.0 + 0.3 * x(1));
    dx(1) = u(1) + 0.2 * x(0) * u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * (4.0 * u(0) * u(0) + 1.0 * u(0) * u(1) - 3.0 * u(1) * u(1)) + kappa * x(0) * u(0) * u(1);
  }
};

// A direction (u0, u1) and an ungrouped throttle u2 ∈ [0.1, 1] with a
// quadratic cost: x0' = u2 u0, x1' = u2 u1, L = ½ u2² + 0.2 u2 u0.
struct DirectionAndThrottle {
  int num_states() const { return 2; }
  int num_controls() const { return 3; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(2) * u(0);
    dx(1) = u(2) * u(1);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(2) * u(2) + 0.2 * u(2) * u(0);
  }
};

struct FixAll {
  int n = 1;
  int num_constraints() const { return n; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < n; ++i) psi(i) = x(i) - 0.1 * (i + 1);
  }
};
struct EndFirst {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - 1.0 + 0.05 * t;
  }
  template <class T>
  T cost(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return t + 0.5 * x(x.size() - 1) * x(x.size() - 1);
  }
};

template <class P>
OcpProblem one_phase(P phase, PhaseOptions o, bool free_end = false, double T = 1.0, double J = 1.0) {
  OcpProblem ocp;
  const int n = phase.num_states();
  ocp.add_phase(make_phase(phase), std::move(o));
  ocp.set_event(0, make_event(FixAll{n}), EventTime::fixed(0.0));
  ocp.set_event(1, make_event(EndFirst{}), free_end ? EventTime::free_time(1.2, 0.5, 3.0) : EventTime::fixed(1.2));
  ocp.set_time_scale(T);
  ocp.set_cost_scale(J);
  return ocp;
}

PhaseOptions grouped(std::vector<std::vector<int>> groups, Eigen::VectorXd scale = {}) {
  PhaseOptions o;
  o.unit_vector_controls = std::move(groups);
  o.state_scale = std::move(scale);
  return o;
}

// H̃(u) at one point (scaled variables), from the scaled phase.
double scaled_h(const IndirectMpbvp& bvp, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                const Eigen::VectorXd& u) {
  PhaseEvaluation e;
  bvp.scaled_phase(0).evaluate(t, x, u, DerivativeOrder::kValue, PhaseVariables::kControls, nullptr, &e);
  return e.L + lambda.dot(e.f);
}

// Brute force over the circle: the best of N angles, refined by golden section.
Eigen::Vector2d brute_force_circle(const IndirectMpbvp& bvp, double t, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& lambda) {
  auto H = [&](double a) { return scaled_h(bvp, t, x, lambda, Eigen::Vector2d(std::cos(a), std::sin(a))); };
  const int N = 20000;
  double best = 0.0, best_h = INFINITY;
  for (int i = 0; i < N; ++i) {
    const double a = -M_PI + 2 * M_PI * i / N;
    const double h = H(a);
    if (h < best_h) best_h = h, best = a;
  }
  double lo = best - 2 * M_PI / N, hi = best + 2 * M_PI / N;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (H(a) < H(b)) hi = b; else lo = a;
  }
  const double a = 0.5 * (lo + hi);
  return Eigen::Vector2d(std::cos(a), std::sin(a));
}

}  // namespace

TEST_CASE("sphere control solve: H affine in a 3-D unit vector gives -b/|b| exactly", "[control][unit_vector]") {
  const Eigen::Vector3d D(2.0, 0.5, 1.5);
  const double T = 1.3;
  const IndirectMpbvp bvp(one_phase(Affine3{}, grouped({{0, 1, 2}}, D), false, T));
  const Eigen::Vector3d x(0.3, -0.7, 0.4), lambda(0.8, -0.25, 0.6);
  const double t = 0.35;
  const ControlSolution c = bvp.solve_control(0, t, x, lambda);
  INFO(c.error);
  REQUIRE(c.ok);
  // b̃ = M̃ᵀ λ̃ with M̃ = T M / D, M = ∂f/∂u at the physical point.
  const Eigen::Vector3d xp = x.cwiseProduct(D);
  Eigen::Matrix3d M;
  M << 1.0, 0.5 * xp(1), 0.0,  //
      0.0, 1.0 + 0.2 * xp(0) * xp(0), -0.4,  //
      -0.3 * xp(2), 0.0, 1.0;
  const Eigen::Vector3d b = (T * D.cwiseInverse().asDiagonal() * M).transpose() * lambda;
  const Eigen::Vector3d expected = -b / b.norm();
  CHECK((c.u - expected).lpNorm<Eigen::Infinity>() < 1e-15);
  CHECK(c.iterations <= 2);
  // The tangent space is ⟂ u, orthonormal, and the Lagrangian's Hessian
  // on it is |b| I (H̃_uu = 0, 2μ = −uᵀb = |b|).
  REQUIRE(c.tangent.rows() == 3);
  REQUIRE(c.tangent.cols() == 2);
  CHECK((c.tangent.transpose() * c.u).norm() < 1e-15);
  CHECK((c.tangent.transpose() * c.tangent - Eigen::Matrix2d::Identity()).norm() < 1e-15);
  CHECK((c.reduced_hessian - b.norm() * Eigen::Matrix2d::Identity()).norm() < 1e-14 * b.norm());
  // H̃ = bᵀu + the control-free drift: −|b| + H̃(u = 0).
  CHECK(c.H == Approx(-b.norm() + scaled_h(bvp, t, x, lambda, Eigen::Vector3d::Zero())).epsilon(1e-14));
}

TEST_CASE("sphere control solve: b = 0 leaves the direction undetermined (kIndependent)", "[control][unit_vector]") {
  const IndirectMpbvp bvp(one_phase(Affine3{}, grouped({{0, 1, 2}})));
  const ControlSolution c = bvp.solve_control(0, 0.2, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d::Zero());
  CHECK_FALSE(c.ok);
  CHECK(c.status == ControlStatus::kIndependent);
  CHECK(c.control == 0);
  CHECK(c.error.find("direction of the unit vector") != std::string::npos);
  CHECK(c.error.find("'u0', 'u1', 'u2'") != std::string::npos);
}

TEST_CASE("sphere control solve: a curved Hamiltonian against brute force over the circle", "[control][unit_vector]") {
  const IndirectMpbvp bvp(one_phase(Curved2{}, grouped({{0, 1}})));
  const double t = 0.4;
  // Costates from small (the quadratic term dominates: −b/|b| is a poor
  // start) to large (nearly affine).
  for (const Eigen::Vector2d& lambda :
       {Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(-1.1, 0.9), Eigen::Vector2d(2.0, 0.4), Eigen::Vector2d(-6.0, -5.0)}) {
    for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.5, -0.3), Eigen::Vector2d(-1.2, 0.8)}) {
      INFO("lambda " << lambda.transpose() << ", x " << x.transpose());
      const ControlSolution c = bvp.solve_control(0, t, x, lambda);
      INFO(c.error);
      REQUIRE(c.ok);
      CHECK(std::abs(c.u.norm() - 1.0) < 1e-15);
      const Eigen::Vector2d brute = brute_force_circle(bvp, t, x, lambda);
      const double Hb = scaled_h(bvp, t, x, lambda, brute);
      CHECK(c.H <= Hb + 1e-14 * (1 + std::abs(Hb)));
      CHECK((c.u - brute).norm() < 1e-6);  // golden section resolves the angle to ~sqrt(eps)
      CHECK(c.reduced_hessian(0, 0) > 0.0);
    }
  }
}

TEST_CASE("sphere control solve: b = 0 with curvature: the eigenvector of the smallest eigenvalue",
          "[control][unit_vector]") {
  // λ = 0 and x0 = 0: H̃ = ½ uᵀWu on the circle, minimised by W's eigenvector of
  // its smallest eigenvalue (no gradient to start from).
  const IndirectMpbvp bvp(one_phase(Curved2{}, grouped({{0, 1}})));
  const ControlSolution c = bvp.solve_control(0, 0.1, Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d::Zero());
  INFO(c.error);
  REQUIRE(c.ok);
  Eigen::Matrix2d W;
  W << 4.0, 0.5, 0.5, -3.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(W);
  CHECK(std::abs(std::abs(c.u.dot(es.eigenvectors().col(0))) - 1.0) < 1e-14);
  CHECK(c.H == Approx(0.5 * es.eigenvalues()(0)).epsilon(1e-14));
  // The Lagrangian's curvature on the circle: λ_max − λ_min.
  CHECK(c.reduced_hessian(0, 0) == Approx(es.eigenvalues()(1) - es.eigenvalues()(0)).epsilon(1e-12));
}

TEST_CASE("sphere control solve: a direction beside a bounded throttle", "[control][unit_vector]") {
  PhaseOptions o = grouped({{0, 1}});
  o.control_lower = Eigen::Vector3d(-INFINITY, -INFINITY, 0.1);
  o.control_upper = Eigen::Vector3d(INFINITY, INFINITY, 1.0);
  const IndirectMpbvp bvp(one_phase(DirectionAndThrottle{}, o));
  // H = ½ s² + s (0.2 u0 + λᵀu): direction −(λ + 0.2 e0)/|·|, then s = clamp(|λ + 0.2 e0|).
  for (const Eigen::Vector2d& lambda : {Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(-2.0, 1.0)}) {
    INFO("lambda " << lambda.transpose());
    const ControlSolution c = bvp.solve_control(0, 0.2, Eigen::Vector2d(0.1, 0.2), lambda);
    INFO(c.error);
    REQUIRE(c.ok);
    const Eigen::Vector2d b = lambda + Eigen::Vector2d(0.2, 0.0);
    CHECK((c.u.head(2) + b / b.norm()).norm() < 1e-14);
    const double s = std::min(1.0, std::max(0.1, b.norm()));
    CHECK(c.u(2) == Approx(s).epsilon(1e-14));
    CHECK(c.at_bound[2] == (b.norm() > 1.0));
    CHECK(c.tangent.cols() == (b.norm() > 1.0 ? 1 : 2));
  }
}

TEST_CASE("sphere control solve: MPBVP Jacobians (implicit function theorem on the sphere) against finite differences",
          "[control][unit_vector]") {
  SECTION("affine 3-D direction, scaled, free final time") {
    const IndirectMpbvp bvp(one_phase(Affine3{}, grouped({{0, 1, 2}}, Eigen::Vector3d(2.0, 0.5, 1.5)), true, 1.3, 0.7));
    MpbvpSolution at;
    at.phases.push_back({Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::MatrixXd(6, 3)});
    at.phases[0].y << 0.3, 0.1, -0.2,  //
        -0.7, 0.4, 0.2,  //
        0.4, 0.5, 0.6,  //
        0.8, -0.5, 0.9,  //
        -0.25, 0.7, -0.4,  //
        0.6, 0.3, -1.1;
    at.parameters = Eigen::VectorXd::Zero(bvp.num_parameters());
    at.parameters(bvp.time_parameter(1)) = 1.1 / 1.3;
    for (int i = 0; i < bvp.num_parameters(); ++i)
      if (i != bvp.time_parameter(1)) at.parameters(i) = 0.1 * (i + 1);
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.max_error < 1e-7);
  }
  SECTION("curved 2-D direction") {
    const IndirectMpbvp bvp(one_phase(Curved2{}, grouped({{0, 1}}), true));
    MpbvpSolution at;
    at.phases.push_back({Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::MatrixXd(4, 3)});
    at.phases[0].y << 0.5, -1.2, 0.2,  //
        -0.3, 0.8, 0.1,  //
        0.3, -1.1, 2.0,  //
        -0.2, 0.9, 0.4;
    at.parameters = Eigen::VectorXd::Constant(bvp.num_parameters(), 0.2);
    at.parameters(bvp.time_parameter(1)) = 1.1;
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.max_error < 1e-7);
  }
  SECTION("direction beside a throttle off its bounds") {
    PhaseOptions o = grouped({{0, 1}});
    o.control_lower = Eigen::Vector3d(-INFINITY, -INFINITY, 0.1);
    o.control_upper = Eigen::Vector3d(INFINITY, INFINITY, 1.0);
    const IndirectMpbvp bvp(one_phase(DirectionAndThrottle{}, o));
    MpbvpSolution at;
    at.phases.push_back({Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::MatrixXd(4, 3)});
    at.phases[0].y << 0.1, 0.2, 0.3,  //
        0.2, -0.1, 0.4,  //
        0.3, -0.5, 0.2,  //
        -0.4, 0.2, 0.5;
    at.parameters = Eigen::VectorXd::Constant(bvp.num_parameters(), 0.1);
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.max_error < 1e-7);
  }
}

TEST_CASE("unit-norm groups: bad declarations are rejected with a message saying what to change",
          "[control][unit_vector][validation]") {
  auto message = [](PhaseOptions o) {
    const OcpProblem ocp = one_phase(Affine3{}, std::move(o));
    const std::string why = ocp.validate();
    if (!why.empty()) CHECK_THROWS_AS(IndirectMpbvp(ocp), std::invalid_argument);
    return why;
  };
  CHECK(message(grouped({{0, 1, 2}})).empty());
  CHECK(message(grouped({{0}})).find("unit_vector_controls[0] has 1 control(s); a unit vector needs at least two") !=
        std::string::npos);
  CHECK(message(grouped({{0, 3}})).find("control index 3 is out of range (the phase has 3 controls)") !=
        std::string::npos);
  CHECK(message(grouped({{-1, 0}})).find("control index -1 is out of range") != std::string::npos);
  CHECK(message(grouped({{1, 1}})).find("control 1 is listed twice") != std::string::npos);
  CHECK(message(grouped({{0, 1}, {1, 2}})).find("unit_vector_controls[1]: control 1 is already in "
                                                "unit_vector_controls[0] (groups must be disjoint)") !=
        std::string::npos);
  PhaseOptions bounded = grouped({{0, 1}});
  bounded.control_lower = Eigen::Vector3d(-1.0, -INFINITY, 0.0);
  CHECK(message(bounded).find("control 0 has a finite box bound; a grouped control must be unbounded") !=
        std::string::npos);
  PhaseOptions upper = grouped({{1, 2}});
  upper.control_upper = Eigen::Vector3d(INFINITY, INFINITY, 2.0);
  CHECK(message(upper).find("control 2 has a finite box bound") != std::string::npos);
  PhaseOptions angle = grouped({{0, 1}});
  angle.angle_controls = {false, true, false};
  CHECK(message(angle).find("control 1 is also flagged in angle_controls") != std::string::npos);
  // Bounds on the controls outside the groups are fine.
  PhaseOptions other = grouped({{0, 1}});
  other.control_lower = Eigen::Vector3d(-INFINITY, -INFINITY, 0.0);
  other.control_upper = Eigen::Vector3d(INFINITY, INFINITY, 1.0);
  CHECK(one_phase(Affine3{}, other).validate().empty());
}
