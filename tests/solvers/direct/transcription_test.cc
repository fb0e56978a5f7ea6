// The Hermite–Simpson NLP's exact sparse derivatives against central finite
// differences of the full NLP (objective, constraints, Lagrangian).

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include <catch2/catch.hpp>

#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"
#include "transcription.h"
#include "two_phase_jump.h"
#include "unit_vector_orbit.h"

using namespace libopt;
using libopt::direct_internal::Transcription;
using libopt::direct_internal::Workspace;

namespace {

// A phase that exercises every derivative term: t-dependent dynamics,
// running cost and path constraints, both end times free, non-unit scales.
struct TimeVaryingPhase {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  int num_path_constraints() const { return 2; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    using std::sin;
    dx(0) = x(1) * (1.0 + 0.1 * t);
    dx(1) = u(0) * u(0) * 0.3 + u(0) - 0.2 * t * x(0) + sin(x(1) * t);
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    return u(0) * u(0) + 0.1 * x(0) * x(1) * t + 0.05 * t * t * u(0);
  }
  template <class T>
  void path_constraints(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&,
                        Vec<T>& g) const {
    g(0) = x(0) * x(0) + u(0) * t - 4.0;
    g(1) = x(1) * u(0) - t * t;
  }
};

struct StartEvent {
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T& t, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - 0.5 * t;
    psi(1) = x(1) * x(1) - 1.0 + t * x(0);
  }
  template <class T>
  T cost(const T& t, const Vec<T>&, const Vec<T>& x, const Vec<T>&) const {
    return t * t + x(1) * t;
  }
};

struct EndEvent {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) * x(1) - 2.0 + 0.1 * t * t;
  }
  template <class T>
  T cost(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    return t + x(0) * x(0) * t;
  }
};

OcpProblem make_time_varying_problem() {
  OcpProblem ocp;
  PhaseOptions opt;
  opt.state_scale = Eigen::Vector2d(2.0, 0.5);
  ocp.add_phase(make_phase(TimeVaryingPhase{}), opt);
  ocp.set_event(0, make_event(StartEvent{}), EventTime::free_time(0.3, -1.0, 1.0),
                {"start", Eigen::Vector2d(1.5, 0.7)});
  ocp.set_event(1, make_event(EndEvent{}), EventTime::free_time(2.0, 1.0, 4.0),
                {"end", Eigen::VectorXd::Constant(1, 3.0)});
  ocp.set_time_scale(1.7);
  ocp.set_cost_scale(2.5);
  return ocp;
}

// The same shape with static parameters in every function: p0 and p2 free
// (p2 with a non-unit scale), p1 fixed.
struct ParametricPhase {
  int num_states() const { return 2; }
  int num_controls() const { return 1; }
  int num_path_constraints() const { return 1; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& dx) const {
    using std::sin;
    dx(0) = x(1) * (1.0 + 0.1 * t) + p(0) * p(0) * 0.3 - p(1) * x(0);
    dx(1) = u(0) * p(2) + sin(x(1) * p(0)) - 0.2 * t * x(0);
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p) const {
    return u(0) * u(0) * p(2) + 0.1 * x(0) * p(0) * t + 0.05 * p(0) * p(2);
  }
  template <class T>
  void path_constraints(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p,
                        Vec<T>& g) const {
    g(0) = x(0) * p(0) + u(0) * t * p(2) - 4.0;
  }
};

struct ParametricStart {
  int num_constraints() const { return 2; }
  template <class T>
  void constraints(const T& t, const Vec<T>&, const Vec<T>& x, const Vec<T>& p, Vec<T>& psi) const {
    psi(0) = x(0) - 0.5 * t * p(0);
    psi(1) = x(1) * x(1) - p(2) + t * x(0);
  }
  template <class T>
  T cost(const T& t, const Vec<T>&, const Vec<T>& x, const Vec<T>& p) const {
    return p(0) * p(0) * p(2) + x(1) * t;
  }
};

struct ParametricEnd {
  int num_constraints() const { return 1; }
  template <class T>
  void constraints(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>& p, Vec<T>& psi) const {
    psi(0) = x(0) * x(1) * p(2) - 2.0 + 0.1 * t * p(0);
  }
  template <class T>
  T cost(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>& p) const {
    return t * p(0) + x(0) * x(0) * p(2) * p(1);
  }
};

OcpProblem make_parametric_problem(bool free_times) {
  OcpProblem ocp;
  PhaseOptions opt;
  opt.state_scale = Eigen::Vector2d(2.0, 0.5);
  ocp.add_phase(make_phase(ParametricPhase{}), opt);
  ocp.set_event(0, make_event(ParametricStart{}),
                free_times ? EventTime::free_time(0.3, -1.0, 1.0) : EventTime::fixed(0.3),
                {"start", Eigen::Vector2d(1.5, 0.7)});
  ocp.set_event(1, make_event(ParametricEnd{}),
                free_times ? EventTime::free_time(2.0, 1.0, 4.0) : EventTime::fixed(2.0),
                {"end", Eigen::VectorXd::Constant(1, 3.0)});
  ocp.add_parameter(ParameterSpec::free("a", 0.8, -2.0, 2.0));
  ocp.add_parameter(ParameterSpec::fixed("b", 0.4));
  ocp.add_parameter(ParameterSpec::free("c", 1.3, 0.5, 3.0, 2.5));
  ocp.set_time_scale(1.7);
  ocp.set_cost_scale(2.5);
  return ocp;
}

struct Check {
  double grad = 0.0, jac = 0.0, hess = 0.0;  // max abs errors, relative to 1 + |value|
};

Check check_derivatives(const Transcription& nlp, unsigned seed,
                        const std::vector<StateGuess>* guess = nullptr) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.1, 0.1), mult(-1.0, 1.0);
  Eigen::VectorXd x = nlp.initial_point(guess);
  for (int i = 0; i < n; ++i) x(i) += noise(rng);
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda(i) = mult(rng);
  const double sigma = 0.7;

  auto f_of = [&](const Eigen::VectorXd& z) {
    Workspace ws;
    double f = 0.0;
    REQUIRE(nlp.objective(z.data(), &ws, &f));
    return f;
  };
  auto g_of = [&](const Eigen::VectorXd& z) {
    Workspace ws;
    Eigen::VectorXd g(m);
    REQUIRE(nlp.constraints(z.data(), &ws, g.data()));
    return g;
  };
  auto dense_jac = [&](const Eigen::VectorXd& z) {
    Workspace ws;
    std::vector<int> r(nlp.jacobian_nonzeros()), c(nlp.jacobian_nonzeros());
    std::vector<double> v(nlp.jacobian_nonzeros());
    nlp.jacobian_structure(r.data(), c.data());
    REQUIRE(nlp.jacobian_values(z.data(), &ws, v.data()));
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    for (size_t k = 0; k < v.size(); ++k) J(r[k], c[k]) += v[k];
    return J;
  };
  auto lagrangian_gradient = [&](const Eigen::VectorXd& z) {
    Workspace ws;
    Eigen::VectorXd g(n);
    REQUIRE(nlp.objective_gradient(z.data(), &ws, g.data()));
    return Eigen::VectorXd(sigma * g + dense_jac(z).transpose() * lambda);
  };

  // Patterns: no duplicate entries; the Hessian lists its lower triangle only.
  {
    std::vector<int> r(nlp.jacobian_nonzeros()), c(nlp.jacobian_nonzeros());
    nlp.jacobian_structure(r.data(), c.data());
    std::set<std::pair<int, int>> seen;
    for (size_t k = 0; k < r.size(); ++k) CHECK(seen.insert({r[k], c[k]}).second);
    std::vector<int> hr(nlp.hessian_nonzeros()), hc(nlp.hessian_nonzeros());
    nlp.hessian_structure(hr.data(), hc.data());
    std::set<std::pair<int, int>> hseen;
    for (size_t k = 0; k < hr.size(); ++k) {
      CHECK(hr[k] >= hc[k]);
      CHECK(hseen.insert({hr[k], hc[k]}).second);
    }
  }

  Check out;
  const double h = 1e-6;
  Workspace ws;
  Eigen::VectorXd grad(n);
  REQUIRE(nlp.objective_gradient(x.data(), &ws, grad.data()));
  const Eigen::MatrixXd J = dense_jac(x);
  std::vector<int> hr(nlp.hessian_nonzeros()), hc(nlp.hessian_nonzeros());
  std::vector<double> hv(nlp.hessian_nonzeros());
  nlp.hessian_structure(hr.data(), hc.data());
  REQUIRE(nlp.hessian_values(x.data(), sigma, lambda.data(), hv.data()));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < hv.size(); ++k) {
    H(hr[k], hc[k]) += hv[k];
    if (hr[k] != hc[k]) H(hc[k], hr[k]) += hv[k];
  }
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const double fd_grad = (f_of(xp) - f_of(xm)) / (2 * h);
    out.grad = std::max(out.grad, std::abs(fd_grad - grad(i)) / (1 + std::abs(grad(i))));
    const Eigen::VectorXd fd_jac = (g_of(xp) - g_of(xm)) / (2 * h);
    out.jac = std::max(out.jac, ((fd_jac - J.col(i)).array().abs() /
                                 (1 + J.col(i).array().abs())).maxCoeff());
    const Eigen::VectorXd fd_hess = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * h);
    out.hess = std::max(out.hess, ((fd_hess - H.col(i)).array().abs() /
                                   (1 + H.col(i).array().abs())).maxCoeff());
  }
  return out;
}

}  // namespace

TEST_CASE("direct NLP derivatives match finite differences: orbit transfer, 5 nodes") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const Transcription nlp(ocp, {Eigen::VectorXd::LinSpaced(5, 0.0, 1.0)});
  CHECK(nlp.num_variables() == 9 * 5);
  CHECK(nlp.num_constraints() == 4 * 2 * 4 + 4 + 2);
  const Check c = check_derivatives(nlp, 1);
  INFO("grad " << c.grad << " jac " << c.jac << " hess " << c.hess);
  CHECK(c.grad < 1e-7);
  CHECK(c.jac < 1e-7);
  CHECK(c.hess < 1e-6);
}

TEST_CASE("direct NLP derivatives match finite differences: two phases, jump, free interface") {
  const OcpProblem ocp = testing::make_two_phase_jump_problem();
  Eigen::VectorXd uneven(4);
  uneven << 0.0, 0.2, 0.7, 1.0;
  const Transcription nlp(ocp, {Eigen::VectorXd::LinSpaced(3, 0.0, 1.0), uneven});
  CHECK(nlp.time_variable(1) == nlp.num_variables() - 1);
  const Check c = check_derivatives(nlp, 2);
  INFO("grad " << c.grad << " jac " << c.jac << " hess " << c.hess);
  CHECK(c.grad < 1e-7);
  CHECK(c.jac < 1e-7);
  CHECK(c.hess < 1e-6);
}

TEST_CASE("direct NLP derivatives match finite differences: path constraints, free ends, scales") {
  const OcpProblem ocp = make_time_varying_problem();
  REQUIRE(ocp.validate().empty());
  Eigen::VectorXd uneven(5);
  uneven << 0.0, 0.1, 0.45, 0.8, 1.0;
  const Transcription nlp(ocp, {uneven});
  const Check c = check_derivatives(nlp, 3);
  INFO("grad " << c.grad << " jac " << c.jac << " hess " << c.hess);
  CHECK(c.grad < 1e-7);
  CHECK(c.jac < 1e-7);
  CHECK(c.hess < 1e-6);
}

TEST_CASE("direct NLP derivatives match finite differences: free static parameters") {
  for (bool free_times : {true, false}) {
    INFO("free times " << free_times);
    const OcpProblem ocp = make_parametric_problem(free_times);
    REQUIRE(ocp.validate().empty());
    Eigen::VectorXd uneven(5);
    uneven << 0.0, 0.1, 0.45, 0.8, 1.0;
    const Transcription nlp(ocp, {uneven});
    REQUIRE(nlp.num_free_parameters() == 2);
    CHECK(nlp.parameter_variable(1) == nlp.num_variables() - 1);
    // Bounds and start in scaled units (p̃ = p / scale).
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    Eigen::VectorXd xl(n), xu(n), gl(m), gu(m);
    nlp.bounds(xl.data(), xu.data(), gl.data(), gu.data());
    CHECK(xl(nlp.parameter_variable(1)) == Approx(0.5 / 2.5));
    CHECK(xu(nlp.parameter_variable(1)) == Approx(3.0 / 2.5));
    const Eigen::VectorXd x0 = nlp.initial_point(nullptr);
    CHECK(x0(nlp.parameter_variable(0)) == Approx(0.8));
    CHECK(x0(nlp.parameter_variable(1)) == Approx(1.3 / 2.5));
    CHECK(nlp.parameters(x0.data())(2) == Approx(1.3));
    const Check c = check_derivatives(nlp, 4 + free_times);
    INFO("grad " << c.grad << " jac " << c.jac << " hess " << c.hess);
    CHECK(c.grad < 1e-7);
    CHECK(c.jac < 1e-7);
    CHECK(c.hess < 1e-6);
  }
}

TEST_CASE("direct NLP derivatives match finite differences: a unit-vector control group") {
  // |u_g|^2 - 1 = 0 at every node and midpoint: 9 points on 5 nodes.
  const OcpProblem ocp = testing::make_unit_vector_orbit();
  const Transcription nlp(ocp, {Eigen::VectorXd::LinSpaced(5, 0.0, 1.0)});
  CHECK(nlp.num_variables() == 9 * 6);
  CHECK(nlp.num_constraints() == 4 * 2 * 4 + 9 + 4 + 2);
  CHECK(nlp.constraint_name(nlp.unit_row(0, 3)) == "phase 0 point 3 unit vector 0 (|u_g|^2 - 1)");
  // The initial point's controls are unit vectors.
  const Eigen::VectorXd x0 = nlp.initial_point(nullptr);
  for (int i = 0; i < nlp.num_points(0); ++i)
    CHECK(x0.segment(nlp.control_index(0, i), 2).norm() == Approx(1.0).epsilon(1e-15));
  const Check c = check_derivatives(nlp, 6);
  INFO("grad " << c.grad << " jac " << c.jac << " hess " << c.hess);
  CHECK(c.grad < 1e-7);
  CHECK(c.jac < 1e-7);
  CHECK(c.hess < 1e-6);
}

TEST_CASE("direct NLP derivatives match finite differences: the five-phase 3-D VLS ascent") {
  // Aerodynamics, staging jumps, a coast without controls, free event
  // times, the orbit insertion: near the cold-start guess (scaled
  // perturbations of 0.1). Ipopt's own derivative checker flags rows here
  // (finite differences 0 against exact −1) because it tests at a random
  // point up to 10 scaled units away, where the vehicle flies underground
  // and the density formula's growth makes defects of 10²⁵, beyond the
  // resolution of a difference of 10⁻⁸: not an error of the derivatives.
  const vls::Configuration c = vls::named_configuration("vls-4stage");
  const double inclination = std::abs(vls::pad_latitude_rad(c));
  const OcpProblem ocp = vls::make_problem_3d(c, vls::Ascent3dOptions{}, inclination, c.mission.target_radius_m);
  const Guess guess = vls::initial_guess_3d(c, ocp, inclination, c.mission.target_radius_m,
                                            vls::Ascent3dOptions{}, vls::AzimuthBranch::kNorthward, 11);
  const OcpProblem applied = guess.apply_to(ocp);
  std::vector<Eigen::VectorXd> tau(applied.num_phases(), Eigen::VectorXd::LinSpaced(4, 0.0, 1.0));
  const Transcription nlp(applied, tau);
  const std::vector<StateGuess> sg = guess.state_guesses();
  const Check ch = check_derivatives(nlp, 7, &sg);
  INFO("grad " << ch.grad << " jac " << ch.jac << " hess " << ch.hess);
  CHECK(ch.grad < 1e-7);
  CHECK(ch.jac < 1e-6);
  CHECK(ch.hess < 1e-5);
}
