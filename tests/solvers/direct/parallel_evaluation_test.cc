// DirectOptions::threads: the transcription's points evaluated on a
// TaskPool give the same values, bit for bit, as on one thread (every sum
// over points is taken in point order), so Ipopt's iterates and the
// solution do not depend on the thread count.

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess3d.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/task_pool.h"
#include "transcription.h"
#include "two_phase_jump.h"
#include "unit_vector_orbit.h"

using namespace libopt;
using libopt::direct_internal::HessianScratch;
using libopt::direct_internal::Transcription;
using libopt::direct_internal::Workspace;

namespace {

// Every evaluation of the NLP at one point, on `pool` (null: serial).
struct Values {
  bool ok = false;
  double f = 0.0;
  std::vector<double> grad, g, jac, hess;
  std::string non_finite;
};

Values evaluate(const Transcription& nlp, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                TaskPool* pool) {
  Values v;
  direct_internal::EvaluationPools pools;  // the pool from the first evaluation on
  pools.first = pools.hessian = {pool, /*always=*/true};
  Workspace ws;
  ws.pool = &pools.first;
  HessianScratch hs;
  hs.pool = &pools.hessian;
  v.grad.resize(nlp.num_variables());
  v.g.resize(nlp.num_constraints());
  v.jac.resize(nlp.jacobian_nonzeros());
  v.hess.resize(nlp.hessian_nonzeros());
  v.ok = nlp.objective(x.data(), &ws, &v.f) && nlp.objective_gradient(x.data(), &ws, v.grad.data()) &&
         nlp.constraints(x.data(), &ws, v.g.data()) && nlp.jacobian_values(x.data(), &ws, v.jac.data());
  v.non_finite = ws.non_finite;
  // Twice with the same scratch: the kept memory must not change a value.
  v.ok = v.ok && nlp.hessian_values(x.data(), 0.7, lambda.data(), v.hess.data(), &hs) &&
         nlp.hessian_values(x.data(), 0.7, lambda.data(), v.hess.data(), &hs);
  return v;
}

// Bitwise equality (NaN-free values: == is exact).
void require_identical(const Values& a, const Values& b) {
  REQUIRE(a.ok == b.ok);
  CHECK(a.non_finite == b.non_finite);
  if (!a.ok) return;
  CHECK(a.f == b.f);
  CHECK(a.grad == b.grad);
  CHECK(a.g == b.g);
  CHECK(a.jac == b.jac);
  CHECK(a.hess == b.hess);
}

// A perturbed start and random multipliers, reproducible.
void random_point(const Transcription& nlp, unsigned seed, Eigen::VectorXd* x, Eigen::VectorXd* lambda) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.05, 0.05), mult(-1.0, 1.0);
  *x = nlp.initial_point(nullptr);
  for (Eigen::Index i = 0; i < x->size(); ++i) (*x)(i) += noise(rng);
  lambda->resize(nlp.num_constraints());
  for (Eigen::Index i = 0; i < lambda->size(); ++i) (*lambda)(i) = mult(rng);
}

void check_thread_counts(const Transcription& nlp, unsigned seed) {
  Eigen::VectorXd x, lambda;
  random_point(nlp, seed, &x, &lambda);
  const Values serial = evaluate(nlp, x, lambda, nullptr);
  REQUIRE(serial.ok);
  for (int threads : {1, 2, 3, 5}) {
    INFO(threads << " threads");
    TaskPool pool(threads);
    require_identical(serial, evaluate(nlp, x, lambda, &pool));
  }
}

OcpProblem vls3d_problem() {
  const vls::Configuration c = vls::named_configuration("vls-4stage");
  return vls::make_problem_3d(c, vls::Ascent3dOptions{}, std::abs(vls::pad_latitude_rad(c)),
                              c.mission.target_radius_m);
}

// One solve on 1 thread and one on 2 (whose first evaluations are timed
// serially and on the pool, then run the faster way): the same iterates.
void check_same_solve(const OcpProblem& ocp, const std::vector<StateGuess>& guess) {
  DirectOptions one;
  const DirectResult a = solve_direct(ocp, &guess, one);
  REQUIRE(a.status == Status::kConverged);
  DirectOptions two = one;
  two.threads = 2;
  const DirectResult b = solve_direct(ocp, &guess, two);
  REQUIRE(b.status == Status::kConverged);
  CHECK(a.summary.threads == 1);
  CHECK(b.summary.threads == 2);
  CHECK(b.summary.iterations == a.summary.iterations);
  CHECK(b.summary.mesh_nodes == a.summary.mesh_nodes);
  CHECK(b.summary.objective == a.summary.objective);
  for (int k = 0; k < ocp.num_phases(); ++k) {
    CHECK(b.phases[k].x == a.phases[k].x);
    CHECK(b.phases[k].u == a.phases[k].u);
  }
}

}  // namespace

TEST_CASE("direct parallel evaluation: the same values, bit for bit, on any thread count") {
  SECTION("orbit transfer, 41 nodes (81 points, several chunks)") {
    const OcpProblem ocp = orbit_raising::make_problem();
    check_thread_counts(Transcription(ocp, {Eigen::VectorXd::LinSpaced(41, 0.0, 1.0)}), 11);
  }
  SECTION("two phases, a jump, a free interface time") {
    const OcpProblem ocp = testing::make_two_phase_jump_problem();
    check_thread_counts(
        Transcription(ocp, {Eigen::VectorXd::LinSpaced(30, 0.0, 1.0), Eigen::VectorXd::LinSpaced(17, 0.0, 1.0)}), 12);
  }
  SECTION("a unit-vector control group") {
    const OcpProblem ocp = testing::make_unit_vector_orbit();
    check_thread_counts(Transcription(ocp, {Eigen::VectorXd::LinSpaced(33, 0.0, 1.0)}), 13);
  }
  SECTION("3-D VLS, five phases with free times, path constraints, 12-variable AD") {
    const OcpProblem ocp = vls3d_problem();
    std::vector<Eigen::VectorXd> mesh(ocp.num_phases(), Eigen::VectorXd::LinSpaced(21, 0.0, 1.0));
    check_thread_counts(Transcription(ocp, mesh), 14);
  }
}

TEST_CASE("direct parallel evaluation: a non-finite point is reported as on one thread") {
  const OcpProblem ocp = orbit_raising::make_problem();
  const Transcription nlp(ocp, {Eigen::VectorXd::LinSpaced(41, 0.0, 1.0)});
  Eigen::VectorXd x, lambda;
  random_point(nlp, 21, &x, &lambda);
  // Points 37 and 60 not finite: the first in point order is named.
  x(nlp.state_index(0, 60) + 2) = std::numeric_limits<double>::quiet_NaN();
  x(nlp.state_index(0, 37)) = std::numeric_limits<double>::quiet_NaN();  // r (θ enters no function)
  const Values serial = evaluate(nlp, x, lambda, nullptr);
  CHECK_FALSE(serial.ok);
  CHECK(serial.non_finite.find("point 37 ") != std::string::npos);
  TaskPool pool(2);
  require_identical(serial, evaluate(nlp, x, lambda, &pool));
}

TEST_CASE("direct: threads gives the same solve, iterate for iterate") {
  SECTION("orbit transfer with refinement") {
    check_same_solve(orbit_raising::make_problem(), {orbit_raising::spiral_state_guess()});
  }
  SECTION("3-D VLS, four burns and a coast, from its cold-start guess") {
    const vls::Configuration c = vls::named_configuration("vls-4stage");
    const double inclination = std::abs(vls::pad_latitude_rad(c)), radius = c.mission.target_radius_m;
    const OcpProblem ocp = vls3d_problem();
    check_same_solve(ocp, vls::initial_guess_3d(c, ocp, inclination, radius, vls::Ascent3dOptions{},
                                                vls::AzimuthBranch::kNorthward, 11)
                              .state_guesses());
  }
}

TEST_CASE("direct: a thread count out of range is invalid input with a message") {
  DirectOptions o;
  std::string why;
  o.threads = -1;
  CHECK_FALSE(o.validate(&why));
  CHECK(why.find("threads") != std::string::npos);
  o.threads = 0;  // one per hardware thread
  CHECK(o.validate(&why));
  const DirectResult r = solve_direct(orbit_raising::make_problem(), nullptr, o);
  CHECK(r.summary.threads >= 1);
}

TEST_CASE("direct parallel evaluation: the gate times both ways, then keeps the faster") {
  TaskPool pool(2);
  for (bool parallel_faster : {true, false}) {
    direct_internal::PoolGate gate;
    gate.pool = &pool;
    for (int i = 0; i < direct_internal::PoolGate::kTrials; ++i) {
      CHECK(gate.use() == nullptr);  // serial trials first
      gate.observe(1e-3);
    }
    for (int i = 0; i < direct_internal::PoolGate::kTrials; ++i) {
      CHECK(gate.use() == &pool);
      gate.observe(parallel_faster ? 5e-4 : 2e-3);
    }
    for (int i = 0; i < 3; ++i) CHECK(gate.use() == (parallel_faster ? &pool : nullptr));
  }
  direct_internal::PoolGate none;  // no pool: always serial
  none.observe(1.0);
  CHECK(none.use() == nullptr);
}
