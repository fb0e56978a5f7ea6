// The indirect core (IndirectMpbvp: libopt/src/indirect.cc) on tiny
// problems with closed forms: state and costate equations λ' = −H_x in
// scaled variables, transversality, jump and Hamiltonian (free time) rows,
// and the MPBVP Jacobians against finite differences.
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/indirect.h"

using namespace libopt;

namespace {

// x1' = x2, x2' = −a x1 + b u + c t,  L = ½ (q x1² + r u²): the minimum
// principle gives u = −b λ2 / r, λ1' = −(q x1 − a λ2), λ2' = −λ1.
struct Oscillator {
  double a = 2.0, b = 0.7, c = 0.3, q = 1.5, r = 0.4;
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = x(1);
    dx(1) = -a * x(0) + b * u(0) + c * t;
  }
  template <class T>
  T running_cost(const T&, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * (q * x(0) * x(0) + r * u(0) * u(0));
  }
};

struct OscillatorStart {
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - 1.0;
    psi(1) = x(1);
  }
};

struct OscillatorEnd {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
  }
  template <class T>
  T cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return t;
  }
};

constexpr double kT = 2.0, kJ = 4.0;
const Eigen::Vector2d kD(3.0, 0.5);

OcpProblem oscillator_problem() {
  OcpProblem ocp;
  PhaseOptions o;
  o.state_scale = kD;
  ocp.add_phase(make_phase(Oscillator{}), o);
  ocp.set_event(0, make_event(OscillatorStart{}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(OscillatorEnd{}), EventTime::free_time(3.0), {"end", {}});
  ocp.set_time_scale(kT);
  ocp.set_cost_scale(kJ);
  return ocp;
}

// Two phases of x' = u with a jump x⁺ = x⁻ + Δ at a free interface time t1
// costing ½ k t1², then L = ½ u² + 1 (time costs) up to a free t2 with
// x(t2) = x_f, from x(0) = 0. The costate is constant (λ' = −H_x = 0) and
// equal across the jump (λ⁻ = −ν1 = λ⁺); H2 = 1 − ½ λ² = 0 at the end gives
// λ = −√2, u = √2; H1 − H2 + k t1 = −1 + k t1 = 0 gives t1 = 1/k; and
// x_f = √2 t2 + Δ gives t2. Multipliers: ν0 = ν1 = √2, ν2 = −√2.
struct Steer {
  double time_cost = 0.0;
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    dx(0) = u(0);
  }
  template <class T>
  T running_cost(const T&, const Vec<T>&, const Vec<T>& u, const Vec<T>&) const {
    return 0.5 * u(0) * u(0) + time_cost;
  }
};

struct AtZero {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0);
  }
};

struct Jump {
  double delta = 0.5, k = 1.0;
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = xp(0) - xm(0) - delta;
  }
  template <class T>
  T cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    return 0.5 * k * t * t;
  }
};

struct Arrive {
  double xf = 3.0;
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = xm(0) - xf;
  }
};

// Scales of the jump problem: time, state, cost, constraints per event.
constexpr double kTj = 0.5, kDj = 2.0, kJj = 3.0;
const double kC[3] = {2.0, 0.25, 5.0};
constexpr double kDelta = 0.5, kK = 1.0, kXf = 3.0;

OcpProblem jump_problem() {
  OcpProblem ocp;
  PhaseOptions o;
  o.state_scale = Eigen::VectorXd::Constant(1, kDj);
  o.name = "first";
  ocp.add_phase(make_phase(Steer{0.0}), o);
  o.name = "second";
  ocp.add_phase(make_phase(Steer{1.0}), o);
  auto scale = [](double c) { return Eigen::VectorXd::Constant(1, c); };
  ocp.set_event(0, make_event(AtZero{}), EventTime::fixed(0.0), {"start", scale(kC[0])});
  ocp.set_event(1, make_event(Jump{kDelta, kK}), EventTime::free_time(0.8), {"jump", scale(kC[1])});
  ocp.set_event(2, make_event(Arrive{kXf}), EventTime::free_time(2.0), {"arrive", scale(kC[2])});
  ocp.set_time_scale(kTj);
  ocp.set_cost_scale(kJj);
  return ocp;
}

}  // namespace

TEST_CASE("indirect: state and costate equations in scaled variables", "[indirect]") {
  const Oscillator p;
  const IndirectMpbvp bvp(oscillator_problem());
  REQUIRE(bvp.num_parameters() == 4);  // t_f, ν̃0 (2), ν̃1 (1)
  REQUIRE(bvp.time_parameter(1) == 0);
  Eigen::VectorXd P(4);
  P << 1.7, 0.1, -0.2, 0.3;
  Eigen::VectorXd y(4);
  y << 0.4, -0.8, 0.25, -0.6;
  const double tau = 0.4;
  Eigen::VectorXd F;
  std::string error;
  REQUIRE(bvp.rhs(0, tau, y, P, F, nullptr, nullptr, &error));
  // The closed form, in physical units, then scaled.
  const double dt = P(0), t = kT * tau * dt;
  const Eigen::Vector2d x = kD.cwiseProduct(y.head(2));
  const Eigen::Vector2d lambda = kJ * y.tail(2).cwiseQuotient(kD);
  const double u = -p.b * lambda(1) / p.r;
  const Eigen::Vector2d f(x(1), -p.a * x(0) + p.b * u + p.c * t);
  const Eigen::Vector2d Hx(p.q * x(0) - p.a * lambda(1), lambda(0));
  const Eigen::Vector2d Fx = dt * kT * f.cwiseQuotient(kD);
  const Eigen::Vector2d Fl = -dt * (kT / kJ) * kD.cwiseProduct(Hx);
  for (int i = 0; i < 2; ++i) {
    CHECK(F(i) == Approx(Fx(i)).epsilon(1e-14));
    CHECK(F(2 + i) == Approx(Fl(i)).epsilon(1e-14));
  }
  const ControlSolution c = bvp.solve_control(0, tau * dt, y.head(2), y.tail(2));
  CHECK(c.u(0) == Approx(u).epsilon(1e-14));
  CHECK(bvp.component_name(0, 3) == "lambda_x1");
}

TEST_CASE("indirect: Jacobians of the costate equations against finite differences", "[indirect]") {
  const IndirectMpbvp bvp(oscillator_problem());
  MpbvpSolution at;
  at.phases.push_back({Eigen::Vector3d(0.0, 0.5, 1.0), Eigen::MatrixXd(4, 3)});
  at.phases[0].y << 0.4, 0.1, -0.3, -0.8, 0.2, 0.9, 0.25, -1.1, 0.6, -0.6, 0.3, 0.7;
  at.parameters = (Eigen::VectorXd(4) << 1.7, 0.1, -0.2, 0.3).finished();
  const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
  INFO(check.worst);
  CHECK(check.entries == 3 * 4 * (4 + 4) + 8 * (2 * 4 + 4));
  CHECK(check.max_error < 1e-7);
}

namespace {

// The closed-form solution of the jump problem as an MPBVP point.
MpbvpSolution jump_solution(const IndirectMpbvp& bvp) {
  const double s2 = std::sqrt(2.0), t1 = 1.0 / kK, t2 = (kXf - kDelta) / s2;
  const double lambda = -s2 * kDj / kJj;  // scaled
  MpbvpSolution s;
  for (int k = 0; k < 2; ++k) {
    MpbvpPhaseMesh m;
    m.tau = Eigen::Vector3d(0.0, 0.5, 1.0);
    m.y.resize(2, 3);
    for (int j = 0; j < 3; ++j) {
      const double x = k == 0 ? s2 * t1 * m.tau(j) : s2 * t1 + kDelta + s2 * (t2 - t1) * m.tau(j);
      m.y(0, j) = x / kDj;
      m.y(1, j) = lambda;
    }
    s.phases.push_back(m);
  }
  s.parameters = Eigen::VectorXd::Zero(bvp.num_parameters());
  s.parameters(bvp.time_parameter(1)) = t1 / kTj;
  s.parameters(bvp.time_parameter(2)) = t2 / kTj;
  const double nu[3] = {s2, s2, -s2};  // physical; ν̃ = ν C / J
  for (int e = 0; e < 3; ++e) s.parameters(bvp.multiplier_offset(e)) = nu[e] * kC[e] / kJj;
  return s;
}

void ends(const MpbvpSolution& s, std::vector<Eigen::VectorXd>& ya, std::vector<Eigen::VectorXd>& yb) {
  ya.clear();
  yb.clear();
  for (const MpbvpPhaseMesh& m : s.phases) {
    ya.push_back(m.y.col(0));
    yb.push_back(m.y.col(m.y.cols() - 1));
  }
}

}  // namespace

TEST_CASE("indirect: transversality, jump and Hamiltonian rows vanish at the closed-form solution",
          "[indirect]") {
  const IndirectMpbvp bvp(jump_problem());
  REQUIRE(bvp.num_parameters() == 5);
  REQUIRE(bvp.num_boundary_conditions() == 9);
  const MpbvpSolution s = jump_solution(bvp);
  std::vector<Eigen::VectorXd> ya, yb;
  ends(s, ya, yb);
  Eigen::VectorXd g;
  std::string error;
  REQUIRE(bvp.boundary(ya, yb, s.parameters, g, nullptr, &error));
  INFO(g.transpose());
  CHECK(g.cwiseAbs().maxCoeff() < 1e-14);
  // The differential equations hold on the mesh: λ̃' = 0 and x̃' = dt·(T/D)·√2.
  for (int k = 0; k < 2; ++k) {
    const double dt = bvp.scaled_event_time(k + 1, s.parameters) - bvp.scaled_event_time(k, s.parameters);
    for (int j = 0; j < 3; ++j) {
      Eigen::VectorXd F;
      REQUIRE(bvp.rhs(k, s.phases[k].tau(j), s.phases[k].y.col(j), s.parameters, F, nullptr, nullptr, &error));
      CHECK(F(0) == Approx(dt * kTj / kDj * std::sqrt(2.0)).epsilon(1e-14));
      CHECK(F(1) == 0.0);
      CHECK(s.phases[k].y(0, 2) - s.phases[k].y(0, 0) == Approx(F(0)).epsilon(1e-14));
    }
  }
  // The trajectory in physical units: H̃ = 0 on the last phase (free end
  // time, no end cost) and λ = −√2 throughout.
  const OcpTrajectory tr = bvp.trajectory(s);
  REQUIRE(tr.ok);
  CHECK(tr.phases[1].H.cwiseAbs().maxCoeff() < 1e-14);
  CHECK(tr.phases[0].lambda(0, 1) == Approx(-std::sqrt(2.0)).epsilon(1e-14));
  CHECK(tr.event_times(2) == Approx((kXf - kDelta) / std::sqrt(2.0)).epsilon(1e-14));
}

TEST_CASE("indirect: boundary rows at an arbitrary point match their closed forms", "[indirect]") {
  const IndirectMpbvp bvp(jump_problem());
  // y = (x̃, λ̃) at the four phase ends, and P.
  std::vector<Eigen::VectorXd> ya{Eigen::Vector2d(0.1, -0.3), Eigen::Vector2d(0.9, -0.5)};
  std::vector<Eigen::VectorXd> yb{Eigen::Vector2d(0.6, -0.4), Eigen::Vector2d(1.4, -0.2)};
  Eigen::VectorXd P(5);
  P << 1.8, 3.1, 0.2, -0.7, 0.4;  // t̃1, t̃2, ν̃0, ν̃1, ν̃2
  Eigen::VectorXd g;
  std::string error;
  REQUIRE(bvp.boundary(ya, yb, P, g, nullptr, &error));
  const double t1 = kTj * P(0);
  auto lam = [](double scaled) { return kJj * scaled / kDj; };  // physical λ
  // Minimised Hamiltonians: H = −½ λ² (+1 in the second phase), scaled by T/J.
  const double H1_end = kTj / kJj * (-0.5 * lam(yb[0](1)) * lam(yb[0](1)));
  const double H2_start = kTj / kJj * (1.0 - 0.5 * lam(ya[1](1)) * lam(ya[1](1)));
  const double H2_end = kTj / kJj * (1.0 - 0.5 * lam(yb[1](1)) * lam(yb[1](1)));
  Eigen::VectorXd expected(9);
  expected << kDj * ya[0](0) / kC[0],                                  // ψ̃0
      ya[0](1) + P(2) * kDj / kC[0],                                   // λ̃⁺ + ∂Φ̃0/∂x̃⁺
      (kDj * (ya[1](0) - yb[0](0)) - kDelta) / kC[1],                 // ψ̃1 (jump)
      yb[0](1) + P(3) * kDj / kC[1],                                   // λ̃⁻ − ∂Φ̃1/∂x̃⁻
      ya[1](1) + P(3) * kDj / kC[1],                                   // λ̃⁺ + ∂Φ̃1/∂x̃⁺
      H1_end - H2_start + kTj / kJj * kK * t1,                         // H⁻ − H⁺ + ∂Φ̃1/∂t̃
      (kDj * yb[1](0) - kXf) / kC[2],                                  // ψ̃2
      yb[1](1) - P(4) * kDj / kC[2],                                   // λ̃⁻ − ∂Φ̃2/∂x̃⁻
      H2_end;                                                          // H⁻ + ∂Φ̃2/∂t̃
  for (int i = 0; i < 9; ++i) {
    INFO(bvp.residual_name(i));
    CHECK(g(i) == Approx(expected(i)).epsilon(1e-14).margin(1e-15));
  }
  CHECK_THAT(bvp.residual_name(5), Catch::Contains("jump") && Catch::Contains("Hamiltonian condition"));
  CHECK_THAT(bvp.residual_name(3), Catch::Contains("lambda-"));
  CHECK(bvp.parameter_name(1) == "time of arrive");
  CHECK(bvp.parameter_name(3) == "nu[0] of jump");
}

TEST_CASE("indirect: Jacobians of the jump problem against finite differences", "[indirect]") {
  const IndirectMpbvp bvp(jump_problem());
  for (int perturbed = 0; perturbed < 2; ++perturbed) {
    MpbvpSolution at = jump_solution(bvp);
    if (perturbed) {
      at.phases[0].y.row(1) << -0.3, -0.35, -0.4;
      at.phases[1].y.row(1) << -0.5, -0.3, -0.2;
      at.phases[1].y(0, 0) += 0.2;
      at.parameters += Eigen::VectorXd::LinSpaced(5, 0.1, 0.5);
    }
    const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
    INFO(check.worst);
    CHECK(check.entries > 0);
    CHECK(check.max_error < 1e-7);
  }
}
