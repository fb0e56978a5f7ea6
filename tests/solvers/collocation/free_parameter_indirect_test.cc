// The indirect path with free static parameters: parameter costates
// (libopt/indirect.h), their exact Jacobians, and the drift problem's optimum.
#include <random>

#include <catch2/catch.hpp>

#include "free_parameter_problems.h"
#include "libopt/derivative_check.h"
#include "libopt/indirect.h"
#include "libopt/solvers/collocation.h"

using namespace libopt;

namespace {

// Two phases, a free interface time with a jump, and the free parameters
// a (p0) and c (p2, scale 2) in every function; b (p1) fixed.
struct ParametricPhase {
  int num_states() const { return 1; }
  int num_controls() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& dx) const {
    dx(0) = u(0) * p(2) + 0.3 * p(0) * x(0) * x(0) + t * p(0) * p(1);
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p) const {
    return 0.5 * p(2) * u(0) * u(0) + 0.2 * p(0) * x(0) * t + 0.1 * p(0) * p(0) * x(0) + u(0) * u(0) * u(0) * 0.05;
  }
};

struct Start {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>& p, Vec<T>& psi) const {
    psi(0) = x(0) - 0.5 * p(0);
  }
  template <class T>
  T cost(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>& p) const {
    return p(0) * p(0) * p(2) + 0.1 * x(0) * p(2);
  }
};

struct Interface {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T& t, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>& p, Vec<T>& psi) const {
    psi(0) = xp(0) - xm(0) - 0.5 * p(2) + 0.01 * t * p(0);
  }
  template <class T>
  T cost(const T& t, const Vec<T>& xm, const Vec<T>&, const Vec<T>& p) const {
    return 0.1 * t * p(0) * xm(0) + 0.2 * t * t;
  }
};

struct End {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>& p, Vec<T>& psi) const {
    psi(0) = x(0) - 1.75 - 0.1 * p(0) * p(2);
  }
  template <class T>
  T cost(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>& p) const {
    return p(2) * x(0) * x(0);
  }
};

OcpProblem make_parametric_problem() {
  OcpProblem ocp;
  PhaseOptions o;
  o.state_scale = Eigen::VectorXd::Constant(1, 2.0);
  ocp.add_phase(make_phase(ParametricPhase{}), o);
  ocp.add_phase(make_phase(ParametricPhase{}), o);
  ocp.set_event(0, make_event(Start{}), EventTime::fixed(0.0), {"start", {}});
  ocp.set_event(1, make_event(Interface{}), EventTime::free_time(1.0, 0.1, 1.9), {"interface", {}});
  ocp.set_event(2, make_event(End{}), EventTime::fixed(2.0), {"end", {}});
  ocp.add_parameter(ParameterSpec::free("a", 0.7, -5.0, 5.0));
  ocp.add_parameter(ParameterSpec::fixed("b", 0.4));
  ocp.add_parameter(ParameterSpec::free("c", 1.3, 0.1, 5.0, 2.0));
  ocp.set_time_scale(1.3);
  ocp.set_cost_scale(1.7);
  return ocp;
}

}  // namespace

TEST_CASE("indirect MPBVP with free parameters: layout and exact Jacobians") {
  const IndirectMpbvp bvp(make_parametric_problem());
  REQUIRE(bvp.num_free_parameters() == 2);
  CHECK(bvp.dimension(0) == 2 * 1 + 2);
  CHECK(bvp.num_parameters() == 1 + 3 + 2);  // t1, ν at three events, a, c
  CHECK(bvp.free_parameter_index(1) == 5);
  CHECK(bvp.component_name(0, 1) == "lambda_a");
  CHECK(bvp.component_name(0, 3) == "lambda_x0");
  std::vector<PhaseGuess> g(2);
  for (int k = 0; k < 2; ++k) {
    g[k].tau = Eigen::VectorXd::LinSpaced(4, 0.0, 1.0);
    g[k].x = Eigen::RowVectorXd::LinSpaced(4, 0.3 + k, 1.0 + k);
    g[k].lambda = Eigen::VectorXd::Constant(1, -0.3);
  }
  MpbvpSolution at = bvp.make_guess(g);
  CHECK(at.parameters(5) == Approx(1.3 / 2.0));
  CHECK(bvp.parameters(at.parameters)(2) == Approx(1.3));
  // Every component away from zero, so that every term is exercised.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  for (auto& ph : at.phases)
    for (Eigen::Index i = 0; i < ph.y.size(); ++i) ph.y.data()[i] += noise(rng);
  at.parameters << 0.8, 0.2, -0.4, 0.3, 0.6, 0.7;
  const DerivativeCheck check = check_mpbvp_derivatives(bvp, at);
  INFO(check.worst);
  CHECK(check.entries > 100);
  CHECK(check.max_error < 1e-7);
}

TEST_CASE("indirect path with a free parameter: drift problem p* = 1/2, J* = 1/4") {
  const CollocationScheme scheme = GENERATE(CollocationScheme::kHermiteSimpson, CollocationScheme::kLobatto4,
                                            CollocationScheme::kLobatto5, CollocationScheme::kLobatto6);
  INFO("scheme " << static_cast<int>(scheme));
  const IndirectMpbvp bvp(testing::make_drift_problem());
  std::vector<PhaseGuess> g(1);
  g[0].tau = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  g[0].x = Eigen::RowVectorXd::LinSpaced(5, 0.0, 1.0);
  CollocationOptions options;
  options.scheme = scheme;
  const CollocationResult r = solve_collocation(bvp, bvp.make_guess(g), options);
  INFO(r.summary.full_report());
  REQUIRE(r.summary.status == Status::kConverged);
  const OcpTrajectory tr = bvp.trajectory(r.solution);
  REQUIRE(tr.ok);
  CHECK(tr.parameters(0) == Approx(0.5).epsilon(1e-10));
  CHECK(tr.phases[0].u(0, 2) == Approx(0.5).epsilon(1e-10));
  // λ_p' = −∂H/∂p = −λ_x = ½ from λ_p(0) = −∂Φ_0/∂p = 0 to
  // λ_p(1) = ∂Φ_1/∂p = p* = ½; scaled by the parameter's scale 0.5.
  const Eigen::MatrixXd& y = r.solution.phases[0].y;
  CHECK(y(1, 0) == Approx(0.0).margin(1e-10));
  CHECK(y(1, y.cols() - 1) == Approx(0.5 * 0.5).epsilon(1e-10));
}
