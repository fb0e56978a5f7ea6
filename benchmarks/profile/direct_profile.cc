// Repeats the direct solve of one problem for profiling:
//   direct_profile orbit|vls|vls3d|vls3d_4stage [runs]
// and prints, per run, the wall time, the objective, Ipopt's counts and
// where the direct solve's time went (DirectSummary's split).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "libopt/freed_memory.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/guess.h"
#include "libopt/problems/vls/guess3d.h"
#include "libopt/solve.h"
#include "libopt/solvers/direct.h"

using namespace libopt;

namespace {

// PROFILE_THREADS=N: DirectOptions::threads; PROFILE_RESTART=N:
// DirectOptions::barrier_restart_iterations. PROFILE_PRINT_LEVEL=N:
// Ipopt's iteration log at print_level N (e.g. 5: one line per iteration
// with the inertia corrections), on stdout. PROFILE_IPOPT="name=value
// name=value": Ipopt options (an integer, else a number, else a string).
void profile_options(DirectOptions* o) {
  if (std::getenv("PROFILE_THREADS")) o->threads = std::atoi(std::getenv("PROFILE_THREADS"));
  if (std::getenv("PROFILE_RESTART")) o->barrier_restart_iterations = std::atoi(std::getenv("PROFILE_RESTART"));
  if (const char* list = std::getenv("PROFILE_IPOPT")) {
    std::istringstream in(list);
    std::string entry;
    while (in >> entry) {
      const size_t eq = entry.find('=');
      if (eq == std::string::npos || eq + 1 == entry.size()) continue;  // no value: ignored
      const std::string name = entry.substr(0, eq), value = entry.substr(eq + 1);
      char* end = nullptr;
      const long i = std::strtol(value.c_str(), &end, 10);
      if (*end == '\0') {
        o->ipopt_integer_options[name] = static_cast<int>(i);
        continue;
      }
      const double x = std::strtod(value.c_str(), &end);
      if (*end == '\0') o->ipopt_numeric_options[name] = x;
      else o->ipopt_string_options[name] = value;
    }
  }
  if (!std::getenv("PROFILE_PRINT_LEVEL")) return;
  o->print_level = std::atoi(std::getenv("PROFILE_PRINT_LEVEL"));
  o->log = [](LogLevel, const std::string& line) { std::printf("  %s\n", line.c_str()); };
}

void orbit() {
  const OcpProblem problem = orbit_raising::make_problem();
  std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  if (std::getenv("PROFILE_FIT")) {  // controls fitted to the spiral (with_fitted_controls)
    Guess g;
    g.phases.resize(1);
    g.phases[0].tau = guess[0].tau;
    g.phases[0].x = guess[0].x;
    guess = with_fitted_controls(problem, g).state_guesses();
  }
  DirectOptions o;
  if (std::getenv("PROFILE_NODES")) o.nodes = std::atoi(std::getenv("PROFILE_NODES"));
  if (std::getenv("PROFILE_VERBOSE"))
    o.log = [](LogLevel, const std::string& line) { std::printf("  %s\n", line.c_str()); };
  profile_options(&o);
  const DirectResult r = solve_direct(problem, &guess, o);
  const auto& x = r.phases.back().x;
  std::printf("orbit: %s r(tf) = %.10f, %d iterations, %d refinements, %d nodes, %.4f s "
              "(evaluations %.4f s, Ipopt %.4f s, mesh %.4f s)\n",
              to_string(r.status).c_str(), x(0, x.cols() - 1), r.summary.iterations,
              r.summary.refinements, r.summary.mesh_nodes, r.summary.wall_time_s,
              r.summary.evaluation_time_s, r.summary.ipopt_time_s, r.summary.mesh_time_s);
}

// State `i` at the end of a solve's trajectory; NaN when it has none (a
// failed solve, e.g. with PROFILE_IPOPT="max_iter=1").
double final_state(const SolveResult& r, int i) {
  if (r.trajectory.phases.empty() || r.trajectory.phases.back().x.cols() == 0) return std::nan("");
  const auto& x = r.trajectory.phases.back().x;
  return x(i, x.cols() - 1);
}

// The direct steps' time split of a libopt::solve run, as text.
std::string direct_split(const SolveResult& r) {
  double e = 0.0, i = 0.0, m = 0.0, d = 0.0;
  for (const SolveStep& s : r.steps) {
    if (s.method.rfind("direct", 0) != 0) continue;
    e += s.evaluation_time_s;
    i += s.ipopt_time_s;
    m += s.mesh_time_s;
    d += s.wall_time_s;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "direct %.4f s: evaluations %.4f s, Ipopt %.4f s, mesh %.4f s", d, e, i, m);
  return buf;
}

// The VLS thesis ascent (PROFILE_CONFIG=name: another named configuration)
// by the direct path from its cold-start guess, as the vls_ascent driver's
// --method direct runs it (verification included).
void vls_thesis() {
  const char* name = std::getenv("PROFILE_CONFIG");
  const vls::Configuration c = vls::named_configuration(name ? name : "thesis");
  const OcpProblem problem = vls::make_problem(c);
  const Guess guess = vls::cold_start_guess(c, problem);
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  profile_options(&o.direct);
  const SolveResult r = solve(problem, o, &guess);
  std::printf("vls: %s m_f = %.7f, %d iterations, %.4f s (%s)\n", to_string(r.status).c_str(),
              final_state(r, 4), r.iterations(), r.wall_time_s, direct_split(r).c_str());
}

// A 3-D ascent due east by the direct path from initial_guess_3d: the
// harness's vls3d/direct row (configuration `thesis`) or its
// vls3d_4stage/direct row (`vls-4stage`).
void vls3d(const std::string& configuration) {
  const vls::Configuration c = vls::named_configuration(configuration);
  // PROFILE_ALTITUDE_KM=dh: the target orbit dh km higher (a neighbour
  // of the default case, cold-started alike).
  const char* dh = std::getenv("PROFILE_ALTITUDE_KM");
  const double inclination = std::abs(vls::pad_latitude_rad(c)),
               radius = c.mission.target_radius_m + (dh ? 1e3 * std::atof(dh) : 0.0);
  const OcpProblem problem = vls::make_problem_3d(c, vls::Ascent3dOptions{}, inclination, radius);
  const Guess guess = vls::initial_guess_3d(c, problem, inclination, radius, vls::Ascent3dOptions{},
                                            vls::AzimuthBranch::kNorthward, 11);
  SolveOptions o;
  o.method = SolveMethod::kDirect;
  o.guess_points = 11;
  if (std::getenv("PROFILE_NODES")) o.direct.nodes = std::atoi(std::getenv("PROFILE_NODES"));
  profile_options(&o.direct);
  const SolveResult r = solve(problem, o, &guess);
  std::printf("vls3d %s: %s m_f = %.7f, %d iterations, %.4f s (%s)\n", configuration.c_str(),
              to_string(r.status).c_str(), final_state(r, 6), r.iterations(), r.wall_time_s,
              direct_split(r).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "orbit";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 10;
  // As the drivers and libopt_bench do, unless PROFILE_RETURN_FREED_MEMORY is set.
  if (!std::getenv("PROFILE_RETURN_FREED_MEMORY")) libopt::keep_freed_memory();
  for (int i = 0; i < runs; ++i) {
    if (which == "vls") vls_thesis();
    else if (which == "vls3d") vls3d("thesis");
    else if (which == "vls3d_4stage") vls3d("vls-4stage");
    else orbit();
  }
  return 0;
}
