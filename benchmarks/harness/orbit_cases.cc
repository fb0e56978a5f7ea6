// Bryson & Ho orbit transfer: collocation by three, five and six stages
// (three: the reference), direct → indirect handoff, and direct Ipopt and
// multiple shooting; each but the handoff per thread count.
#include <algorithm>
#include <utility>

#include "cases.h"
#include "libopt/indirect.h"
#include "libopt/problems/orbit_raising.h"
#include "libopt/solvers/collocation.h"
#include "libopt/solvers/direct.h"
#include "libopt/solvers/shooting.h"
#include "solver_outcomes.h"

namespace bench {

using namespace libopt;

namespace {

constexpr const char* kProblem = "orbit_transfer";
const std::string kReference = std::string(kProblem) + "/collocation";

// The driver's cold start: the spiral state guess, costates a constant.
MpbvpSolution cold_guess(const IndirectMpbvp& bvp) {
  PhaseGuess g;
  static_cast<StateGuess&>(g) = orbit_raising::spiral_state_guess();
  g.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  return bvp.make_guess({g});
}

// The objective is r(t_f), not the cost −r(t_f) the statement minimises.
double final_radius(const IndirectMpbvp& bvp, const MpbvpSolution& s) {
  const OcpTrajectory tr = bvp.trajectory(s);
  const auto& x = tr.phases.back().x;
  return x(0, x.cols() - 1);
}

double final_radius(const DirectResult& r) {
  const auto& x = r.phases.back().x;
  return x(0, x.cols() - 1);
}

CollocationResult collocate(const IndirectMpbvp& bvp, const MpbvpSolution& guess, double tolerance,
                            CollocationScheme scheme = CollocationScheme::kHermiteSimpson, int threads = 1) {
  CollocationOptions o;
  o.residual_tolerance = tolerance;
  o.scheme = scheme;
  o.threads = threads;
  return solve_collocation(bvp, guess, o);
}

DirectResult transcribe(const IndirectMpbvp& bvp, int threads = 1) {
  const std::vector<StateGuess> guess = {orbit_raising::spiral_state_guess()};
  return solve_direct(bvp.problem(), &guess, direct_options(threads));
}

Outcome collocation(double tolerance, CollocationScheme scheme, int threads) {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  const CollocationResult r = collocate(bvp, cold_guess(bvp), tolerance, scheme, threads);
  return outcome_of(r, final_radius(bvp, r.solution));
}

Outcome direct(int threads) {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  const DirectResult r = transcribe(bvp, threads);
  return outcome_of(r, r.phases.empty() ? 0.0 : final_radius(r));
}

// Ipopt from the cold start, then collocation from its costate estimates
// (to_indirect_guess), as vls_ascent --method direct+indirect does.
Outcome direct_then_indirect(double tolerance) {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  const DirectResult d = transcribe(bvp);
  const Outcome first = outcome_of(d, d.phases.empty() ? 0.0 : final_radius(d));
  if (!first.converged) return first;
  const CollocationResult r = collocate(bvp, to_indirect_guess(bvp, d), tolerance);
  return handoff(first, outcome_of(r, final_radius(bvp, r.solution)));
}

Outcome shooting(int threads, int segments) {
  IndirectMpbvp bvp(orbit_raising::make_problem());
  ShootingOptions o;
  o.segments_per_phase = segments;
  o.threads = threads;
  const ShootingResult r = solve_shooting(bvp, cold_guess(bvp), o);
  return outcome_of(r, final_radius(bvp, r.solution));
}

}  // namespace

std::vector<Case> orbit_cases(const std::vector<int>& threads, bool quick) {
  // The orbit_raising driver's defect tolerance and segments (1e-8, 16);
  // --quick needs a third of the mesh points and a quarter of the segments.
  const double tolerance = quick ? 1e-6 : 1e-8;
  const int segments = quick ? 4 : 16;
  std::vector<Case> cases;
  const std::pair<const char*, CollocationScheme> schemes[] = {
      {"collocation", CollocationScheme::kHermiteSimpson},
      {"collocation_lobatto5", CollocationScheme::kLobatto5},
      {"collocation_lobatto6", CollocationScheme::kLobatto6}};
  for (const auto& [method, scheme] : schemes)
    for (int t : threads)
      cases.push_back({kProblem, method, t, kReference, [=, s = scheme]() { return collocation(tolerance, s, t); }});
  cases.push_back({kProblem, "direct+indirect", 1, kReference, [=]() { return direct_then_indirect(tolerance); }});
  for (int t : threads) cases.push_back({kProblem, "direct", t, kReference, [=]() { return direct(t); }});
  for (int t : threads)
    cases.push_back({kProblem, "shooting", t, kReference, [=]() { return shooting(t, segments); }});
  return cases;
}

}  // namespace bench
