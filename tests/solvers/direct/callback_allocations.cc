// Issue #14: Ipopt's callbacks allocate nothing once the sizes are known.
// Every heap allocation of the process is counted while the transcription
// evaluates f, ∇f, g, the constraint Jacobian and the Lagrangian Hessian at
// new points: after a warm-up, the count must stay zero. Its own executable, since counting takes over the process's
// allocator: under AddressSanitizer through its allocation hooks, else by
// interposing malloc (glibc's __libc_malloc does the work).

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/solvers/task_pool.h"
#include "transcription.h"
#include "two_phase_jump.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void count_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#ifdef __SANITIZE_ADDRESS__
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, size_t) { count_allocation(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int g_hooks = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
extern "C" void* __libc_malloc(size_t size);
extern "C" void* malloc(size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
#endif

using namespace libopt;
using libopt::direct_internal::EvaluationPools;
using libopt::direct_internal::HessianScratch;
using libopt::direct_internal::Transcription;
using libopt::direct_internal::Workspace;

namespace {

// Allocations while every callback runs at `rounds` new points, after two
// warm-up points; `pool` null: serial.
long callback_allocations(const Transcription& nlp, TaskPool* pool, int rounds = 3) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.01, 0.01), mult(-1.0, 1.0);
  std::vector<Eigen::VectorXd> points;
  const Eigen::VectorXd x0 = nlp.initial_point(nullptr);
  for (int r = 0; r < rounds + 2; ++r) {
    Eigen::VectorXd x = x0;
    for (int i = 0; i < n; ++i) x(i) += noise(rng);
    points.push_back(x);
  }
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda(i) = mult(rng);
  EvaluationPools pools;
  pools.first = pools.hessian = {pool, /*always=*/true};
  Workspace ws;
  ws.pool = &pools.first;
  HessianScratch hs;
  hs.pool = &pools.hessian;
  std::vector<double> grad(n), g(m), jac(nlp.jacobian_nonzeros()), hess(nlp.hessian_nonzeros());
  bool ok = true;
  auto evaluate_all = [&](const Eigen::VectorXd& x) {
    ws.valid = false;  // a new x, as Ipopt's new_x
    double f = 0.0;
    ok = nlp.objective(x.data(), &ws, &f) && ok;
    ok = nlp.objective_gradient(x.data(), &ws, grad.data()) && ok;
    ok = nlp.constraints(x.data(), &ws, g.data()) && ok;
    ok = nlp.jacobian_values(x.data(), &ws, jac.data()) && ok;
    ok = nlp.hessian_values(x.data(), 0.7, lambda.data(), hess.data(), &hs) && ok;
  };
  evaluate_all(points[0]);
  evaluate_all(points[1]);
  g_allocations = 0;
  g_counting = true;
  for (int r = 0; r < rounds; ++r) evaluate_all(points[2 + r]);
  g_counting = false;
  REQUIRE(ok);
  return g_allocations.load();
}

// Serially, and through the pool's code path on the calling thread (a
// pool of one thread). A pool's worker threads keep per-thread scratch as
// the calling thread does; each allocates its own on its first evaluation
// of each phase's sizes, and which points a worker gets varies, so a count
// on several threads would not be reproducible.
void check_no_allocations(const OcpProblem& ocp, const std::vector<Eigen::VectorXd>& mesh) {
  const Transcription nlp(ocp, mesh);
  CHECK(callback_allocations(nlp, nullptr) == 0);
  TaskPool pool(1);
  CHECK(callback_allocations(nlp, &pool) == 0);
}

std::vector<Eigen::VectorXd> uniform(int phases, int nodes) {
  return std::vector<Eigen::VectorXd>(phases, Eigen::VectorXd::LinSpaced(nodes, 0.0, 1.0));
}

}  // namespace

TEST_CASE("direct callbacks allocate nothing at new points") {
  SECTION("the counter sees an allocation") {
    g_allocations = 0;
    g_counting = true;
    std::vector<double>* v = new std::vector<double>(1000);
    g_counting = false;
    delete v;
    CHECK(g_allocations.load() >= 2);
  }
  SECTION("VLS thesis ascent: a statement parameter, events of 12 variables") {
    const OcpProblem ocp = vls::make_problem(vls::named_configuration("thesis"));
    check_no_allocations(ocp, uniform(ocp.num_phases(), 21));
  }
  SECTION("3-D VLS, four burns and a coast: 12-slot AD, atan2, events of 15 variables") {
    const vls::Configuration c = vls::named_configuration("vls-4stage");
    const OcpProblem ocp = vls::make_problem_3d(c, vls::Ascent3dOptions{}, std::abs(vls::pad_latitude_rad(c)),
                                                c.mission.target_radius_m);
    check_no_allocations(ocp, uniform(ocp.num_phases(), 21));
  }
  SECTION("two phases, a jump, a free interface time") {
    const OcpProblem ocp = testing::make_two_phase_jump_problem();
    check_no_allocations(ocp, uniform(ocp.num_phases(), 30));
  }
}
