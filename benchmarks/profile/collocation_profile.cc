// Repeats the collocation solve of one problem from its cold start for
// profiling:
//   collocation_profile orbit|vls [runs]
// orbit: the harness's orbit_transfer/collocation row (defect 1e-8 from the
// spiral states and constant costates); vls: vls_thesis/collocation
// (libopt::solve, defect 1e-6, from vls::cold_start_guess, verification
// included). Prints per run the answer, the counts and the wall time.
// PROFILE_VERBOSE: Newton's and the mesh passes' lines, timed from the
// solve's start; PROFILE_GUESS_POINTS (orbit): the spiral guess's points
// (default 21, as the harness); PROFILE_MAX_REFINEMENTS (orbit): stop
// after that many mesh passes (the answer of an earlier pass);
// PROFILE_UMFPACK (orbit): UMFPACK instead of KLU for the sparse part;
// PROFILE_THREADS: CollocationOptions::threads (default 1).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "libopt/freed_memory.h"
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/solve.h"
#include "libopt/solvers/collocation.h"

using namespace libopt;

namespace {

// PROFILE_SCHEME=3|4|5: the collocation formula (default: the library's).
CollocationScheme scheme() {
  const char* s = std::getenv("PROFILE_SCHEME");
  if (!s) return CollocationOptions{}.scheme;
  const std::string v = s;
  return v == "6"   ? CollocationScheme::kLobatto6
         : v == "5" ? CollocationScheme::kLobatto5
         : v == "4" ? CollocationScheme::kLobatto4
                    : CollocationScheme::kHermiteSimpson;
}

int threads() {
  const char* t = std::getenv("PROFILE_THREADS");
  return t ? std::atoi(t) : 1;
}

void orbit() {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  PhaseGuess g;
  const char* gp = std::getenv("PROFILE_GUESS_POINTS");
  static_cast<StateGuess&>(g) = orbit_raising::spiral_state_guess({}, gp ? std::atoi(gp) : 21);
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  CollocationOptions o;
  o.residual_tolerance = 1e-8;
  o.scheme = scheme();
  if (const char* m = std::getenv("PROFILE_MAX_REFINEMENTS")) o.max_refinements = std::atoi(m);
  if (std::getenv("PROFILE_UMFPACK")) o.newton.linear_solver = SparseLuBackend::kUmfpack;
  o.threads = threads();
  const auto start = std::chrono::steady_clock::now();
  if (std::getenv("PROFILE_VERBOSE"))  // each line with the time since the solve began
    o.newton.log = [start](LogLevel, const std::string& line) {
      const std::chrono::duration<double> t = std::chrono::steady_clock::now() - start;
      std::printf("  %8.5f s  %s\n", t.count(), line.c_str());
    };
  const CollocationResult r = solve_collocation(bvp, bvp.make_guess({g}), o);
  const OcpTrajectory tr = bvp.trajectory(r.solution);
  const auto& x = tr.phases.back().x;
  const CollocationSummary& s = r.summary;
  std::printf("orbit: %s r(tf) = %.17g, %d Newton iterations, %d refinements, %d points, "
              "%d rhs, %d Jacobians, %.5f s\n",
              to_string(s.status).c_str(), x(0, x.cols() - 1), s.newton_iterations, s.refinements,
              s.mesh_points, s.rhs_evaluations, s.jacobian_evaluations, s.wall_time_s);
}

void vls_thesis() {
  const vls::Configuration c = vls::named_configuration("thesis");
  const OcpProblem problem = vls::make_problem(c);
  SolveOptions o;
  o.method = SolveMethod::kCollocation;
  o.collocation.residual_tolerance = 1e-6;
  o.collocation.newton.max_iterations = 40;
  o.collocation.scheme = scheme();
  o.collocation.threads = threads();
  if (std::getenv("PROFILE_VERBOSE"))
    o.log = [](LogLevel, const std::string& line) { std::printf("  %s\n", line.c_str()); };
  const Guess guess = vls::cold_start_guess(c, problem);
  const SolveResult r = solve(problem, o, &guess);
  const auto& p = r.trajectory.phases.back();
  std::printf("vls: %s m_f = %.9f, %d iterations, %.4f s (", to_string(r.status).c_str(),
              p.x(4, p.x.cols() - 1), r.iterations(), r.wall_time_s);
  for (const SolveStep& st : r.steps) std::printf(" %s %.4f s;", st.method.c_str(), st.wall_time_s);
  std::printf(")\n");
  if (!r.verified) std::printf("  %s\n", r.message.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "orbit";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 10;
  // As the drivers and libopt_bench do, unless PROFILE_RETURN_FREED_MEMORY is set.
  if (!std::getenv("PROFILE_RETURN_FREED_MEMORY")) libopt::keep_freed_memory();
  for (int i = 0; i < runs; ++i) {
    if (which == "vls") vls_thesis();
    else orbit();
  }
  return 0;
}
