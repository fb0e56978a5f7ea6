// Repeats the direct solve of one problem for profiling:
//   direct_profile orbit|vls [runs]
// and prints, per run, the wall time, the objective and Ipopt's counts.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/solve.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

void orbit() {
  const OcpProblem problem = orbit_raising::make_problem();
  const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  DirectOptions o;
  if (std::getenv("PROFILE_NODES")) o.nodes = std::atoi(std::getenv("PROFILE_NODES"));
  if (std::getenv("PROFILE_VERBOSE"))
    o.log = [](LogLevel, const std::string& line) { std::printf("  %s\n", line.c_str()); };
  const DirectResult r = solve_direct(problem, &guess, o);
  const auto& x = r.phases.back().x;
  std::printf("orbit: %s r(tf) = %.10f, %d iterations, %d refinements, %d nodes, %.4f s\n",
              to_string(r.status).c_str(), x(0, x.cols() - 1), r.summary.iterations,
              r.summary.refinements, r.summary.mesh_nodes, r.summary.wall_time_s);
}

// The VLS thesis ascent by the direct path from its cold-start guess, as
// the vls_ascent driver's --method direct runs it (verification included).
void vls_thesis() {
  const vls::Configuration c = vls::named_configuration("thesis");
  const OcpProblem problem = vls::make_problem(c);
  const Guess guess = vls::cold_start_guess(c, problem);
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  const SolveResult r = solve(problem, o, &guess);
  const auto& p = r.trajectory.phases.back();
  std::printf("vls: %s m_f = %.7f, %d iterations, %.4f s\n", to_string(r.status).c_str(),
              p.x(4, p.x.cols() - 1), r.iterations(), r.wall_time_s);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "orbit";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 10;
  for (int i = 0; i < runs; ++i) {
    if (which == "vls") vls_thesis(); else orbit();
  }
  return 0;
}
