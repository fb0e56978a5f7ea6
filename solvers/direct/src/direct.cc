#include "libopt/solvers/direct.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "ipopt_adapter.h"
#include "transcription.h"

namespace libopt {

using direct_internal::IpoptRun;
using direct_internal::Transcription;

std::string to_string(DirectScheme scheme) {
  switch (scheme) {
    case DirectScheme::kHermiteSimpson: return "hermite_simpson";
  }
  return "unknown";
}

bool DirectOptions::validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (scheme != DirectScheme::kHermiteSimpson) return fail("scheme: unknown");
  if (nodes < 2) return fail("nodes must be at least 2 (got " + std::to_string(nodes) + ")");
  for (size_t k = 0; k < phase_nodes.size(); ++k)
    if (phase_nodes[k] < 2)
      return fail("phase_nodes[" + std::to_string(k) + "] must be at least 2");
  if (!(std::isfinite(tolerance) && tolerance > 0)) return fail("tolerance must be positive");
  if (max_iterations < 0) return fail("max_iterations must be non-negative");
  if (barrier_restart_iterations < 0) return fail("barrier_restart_iterations must be non-negative (0: off)");
  if (!(std::isfinite(mesh_tolerance) && mesh_tolerance > 0))
    return fail("mesh_tolerance must be positive");
  if (max_refinements < 0) return fail("max_refinements must be non-negative");
  if (max_nodes < 2) return fail("max_nodes must be at least 2");
  if (!(std::isfinite(corner_resolution) && corner_resolution > 0 && corner_resolution <= 1))
    return fail("corner_resolution must be in (0, 1]");
  if (!(std::isfinite(active_tolerance) && active_tolerance >= 0))
    return fail("active_tolerance must be non-negative");
  if (!(std::isfinite(max_barrier_parameter) && max_barrier_parameter >= 0))
    return fail("max_barrier_parameter must be non-negative (0: Ipopt's default)");
  if (threads < 0 || threads > 1024) return fail("threads must lie in [0, 1024] (0: one per hardware thread)");
  if (print_level < 0 || print_level > 12) return fail("print_level must be in 0..12");
  return true;
}

std::string DirectSummary::brief_report() const {
  std::ostringstream s;
  s << "direct (Ipopt): " << to_string(status) << ", J = " << objective << ", " << iterations
    << " iterations, " << refinements << " refinements, " << mesh_nodes
    << " nodes, error estimate " << error_estimate << ", " << wall_time_s << " s";
  return s.str();
}

std::string DirectSummary::full_report() const {
  std::ostringstream s;
  s << "Direct transcription (Hermite-Simpson) through Ipopt\n"
    << "  status:               " << to_string(status) << "\n"
    << "  message:              " << message << "\n"
    << "  Ipopt status:         " << ipopt_status << "\n"
    << "  objective (physical): " << objective << "\n"
    << "  Ipopt iterations:     " << iterations << " (last mesh " << last_iterations << ")\n"
    << "  evaluations:          " << constraint_evaluations << " g, " << jacobian_evaluations
    << " Jacobian, " << hessian_evaluations << " Hessian\n"
    << "  constraint violation: " << constraint_violation << "\n"
    << "  mesh refinements:     " << refinements << "\n"
    << "  mesh nodes:           " << mesh_nodes << " (NLP " << variables << " variables, "
    << constraints << " constraints)\n"
    << "  error estimate:       " << error_estimate << (mesh_converged ? " (met)" : " (not met)")
    << "\n"
    << "  path junctions:       " << junction_intervals << " intervals, corner error estimate "
    << corner_error_estimate << "; " << node_only_path_constraints
    << " state constraints at the nodes only\n"
    << "  evaluation threads:   " << threads << "\n"
    << "  barrier restarts:     " << barrier_restarts << " (first mesh)\n"
    << "  Hessian:              " << (hessian_fallback ? "limited-memory (" + hessian_fallback_reason + ")" : std::string("as requested")) << "\n"
    << "  wall time:            " << wall_time_s << " s (evaluations " << evaluation_time_s << " s, Ipopt "
    << ipopt_time_s << " s, mesh refinement " << mesh_time_s << " s)\n";
  return s.str();
}

namespace {

// Splits the intervals whose error exceeds the target, and the junction
// intervals (`corner`) longer than `resolution`.
std::vector<Eigen::VectorXd> refine(const Transcription& nlp, const std::vector<Eigen::VectorXd>& error,
                                    double target, const std::vector<std::vector<bool>>& corner,
                                    double resolution) {
  std::vector<Eigen::VectorXd> mesh(nlp.num_phases());
  for (int k = 0; k < nlp.num_phases(); ++k) {
    const Eigen::VectorXd& tn = nlp.node_tau(k);
    std::vector<double> out{tn(0)};
    for (Eigen::Index j = 0; j + 1 < tn.size(); ++j) {
      int pieces = 1;
      const double dtau = tn(j + 1) - tn(j);
      if (error[k](j) > target) {
        // The estimate falls like Δτ⁴ (or faster) with the interval size.
        const double ratio = error[k](j) / target;
        pieces = std::isfinite(ratio) ? static_cast<int>(std::ceil(std::pow(ratio, 0.25))) : 4;
        pieces = std::min(std::max(pieces, 2), 4);
      }
      if (!corner.empty() && corner[k][j] && dtau > resolution) {
        // A corner's estimate falls slowly: halve towards the resolution,
        // at most four pieces per refinement (bounded growth per mesh).
        const int needed = static_cast<int>(std::ceil(dtau / resolution - 1e-9));
        pieces = std::max(pieces, std::min(std::max(needed, 2), 4));
      }
      for (int p = 1; p <= pieces; ++p) out.push_back(tn(j) + dtau * p / pieces);
    }
    out.back() = 1.0;
    mesh[k] = Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
  }
  return mesh;
}

// Splits the error estimate into what the target judges and the resolved
// junction intervals' part; counts the junction intervals and says whether
// any is still longer than the resolution.
struct CornerSplit {
  std::vector<Eigen::VectorXd> judged;  // resolved junction intervals: 0
  double judged_max = 0.0, corner_max = 0.0;
  int junction_intervals = 0;
  bool unresolved = false;
};

CornerSplit split_corners(const Transcription& nlp, const std::vector<Eigen::VectorXd>& error,
                          const std::vector<std::vector<bool>>& corner, double resolution) {
  CornerSplit out;
  out.judged = error;
  for (int k = 0; k < nlp.num_phases(); ++k) {
    const Eigen::VectorXd& tn = nlp.node_tau(k);
    for (Eigen::Index j = 0; j + 1 < tn.size(); ++j) {
      if (!corner.empty() && corner[k][j]) {
        ++out.junction_intervals;
        if (tn(j + 1) - tn(j) > resolution) {
          out.unresolved = true;
        } else {
          out.corner_max = std::max(out.corner_max, error[k](j));
          out.judged[k](j) = 0.0;
        }
      }
      out.judged_max = std::max(out.judged_max, out.judged[k](j));
    }
  }
  return out;
}

int total_nodes(const std::vector<Eigen::VectorXd>& mesh) {
  int n = 0;
  for (const auto& m : mesh) n += static_cast<int>(m.size());
  return n;
}

double violation(const Transcription& nlp, const Eigen::VectorXd& x) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  Eigen::VectorXd xl(n), xu(n), gl(m), gu(m), g(m);
  nlp.bounds(xl.data(), xu.data(), gl.data(), gu.data());
  direct_internal::Workspace ws;
  if (!nlp.constraints(x.data(), &ws, g.data())) return std::numeric_limits<double>::infinity();
  double v = 0.0;
  for (int i = 0; i < m; ++i) v = std::max({v, gl(i) - g(i), g(i) - gu(i)});
  return v;
}

void fill_result(const OcpProblem& problem, const Transcription& nlp, const IpoptRun& run,
                 DirectResult* result) {
  const int N = problem.num_phases();
  const double T = problem.time_scale(), J = problem.cost_scale();
  const double* x = run.x.data();
  std::vector<Eigen::MatrixXd> lambda;
  std::vector<Eigen::VectorXd> nu;
  nlp.costates(x, run.lambda.data(), &lambda, &nu);
  result->phases.assign(N, {});
  result->event_times.resize(N + 1);
  for (int e = 0; e <= N; ++e) result->event_times(e) = T * nlp.scaled_event_time(x, e);
  for (int k = 0; k < N; ++k) {
    DirectPhaseTrajectory& p = result->phases[k];
    const ScaledPhase& sp = nlp.scaled_phase(k);
    const int n = problem.num_states(k), m = problem.num_controls(k), P = nlp.num_points(k);
    const double ta = result->event_times(k), tb = result->event_times(k + 1);
    p.tau.resize(P);
    p.t.resize(P);
    p.x.resize(n, P);
    p.u.resize(m, P);
    p.lambda.resize(n, P);
    for (int i = 0; i < P; ++i) {
      p.tau(i) = nlp.point_tau(k, i);
      p.t(i) = ta + p.tau(i) * (tb - ta);
      p.x.col(i) = Eigen::Map<const Eigen::VectorXd>(x + nlp.state_index(k, i), n)
                       .cwiseProduct(sp.state_scale());
      p.u.col(i) = Eigen::Map<const Eigen::VectorXd>(x + nlp.control_index(k, i), m);
      p.lambda.col(i) = sp.physical_costate(lambda[k].col(i));
    }
    p.node_tau = nlp.node_tau(k);
    // Angle controls: the NLP may place each point on any branch; report a
    // continuous history.
    const std::vector<bool>& angle = problem.phase_options(k).angle_controls;
    for (int c = 0; c < m && c < static_cast<int>(angle.size()); ++c)
      if (angle[c])
        for (int i = 1; i < P; ++i) p.u(c, i) = direct_internal::unwrap_near(p.u(c, i), p.u(c, i - 1));
  }
  result->nu = nu;
  result->nu_physical.resize(N + 1);
  for (int e = 0; e <= N; ++e)
    result->nu_physical[e] = J * nu[e].cwiseQuotient(problem.constraint_scale(e));
  result->summary.objective = J * run.objective;
  const int nq = nlp.num_free_parameters();
  const std::vector<int> free = problem.free_parameters();
  result->free_parameters.resize(nq);
  result->free_parameter_bound_multipliers.resize(nq);
  for (int j = 0; j < nq; ++j) {
    const int v = nlp.parameter_variable(j);
    const double s = problem.parameter(free[j]).scale;
    result->free_parameters(j) = s * x[v];
    // Ipopt's stationarity: ∇J̃ − z_L + z_U + ... = 0 per scaled variable.
    const double zl = run.z_lower.size() ? run.z_lower(v) : 0.0;
    const double zu = run.z_upper.size() ? run.z_upper(v) : 0.0;
    result->free_parameter_bound_multipliers(j) = J * (zu - zl) / s;
  }
}

void count_evaluations(const IpoptRun& run, DirectSummary* sum) {
  sum->constraint_evaluations += run.constraint_evaluations;
  sum->jacobian_evaluations += run.jacobian_evaluations;
  sum->hessian_evaluations += run.hessian_evaluations;
  sum->evaluation_time_s += run.evaluation_time_s;
  sum->ipopt_time_s += run.ipopt_time_s;
}

// Adds the wall time of its scope to *total (DirectSummary::mesh_time_s).
class ScopeTimer {
 public:
  explicit ScopeTimer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

DirectResult solve_direct(const OcpProblem& problem, const std::vector<StateGuess>* guess,
                          const DirectOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  DirectResult result;
  DirectSummary& sum = result.summary;
  auto finish = [&](Status status, const std::string& message) {
    sum.status = status;
    sum.message = message;
    if (sum.hessian_fallback)
      sum.message += " (" + sum.hessian_fallback_reason + ": limited-memory Hessian used)";
    result.status = status;
    sum.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    return result;
  };
  std::string why;
  if (!options.validate(&why)) return finish(Status::kInvalidInput, "invalid options: " + why);
  why = problem.validate();
  if (!why.empty()) return finish(Status::kInvalidInput, "invalid problem: " + why);
  const int N = problem.num_phases();
  if (!options.phase_nodes.empty() && static_cast<int>(options.phase_nodes.size()) != N)
    return finish(Status::kInvalidInput,
                  "invalid options: phase_nodes has " + std::to_string(options.phase_nodes.size()) +
                      " entries for " + std::to_string(N) + " phases");

  std::vector<Eigen::VectorXd> mesh(N);
  for (int k = 0; k < N; ++k) {
    const int M = options.phase_nodes.empty() ? options.nodes : options.phase_nodes[k];
    mesh[k] = Eigen::VectorXd::LinSpaced(M, 0.0, 1.0);
  }
  std::unique_ptr<Transcription> nlp;
  Eigen::VectorXd x0;
  direct_internal::PathMask node_only;
  try {
    nlp = std::make_unique<Transcription>(problem, mesh);
    x0 = nlp->initial_point(guess);
    if (options.state_constraints_at_nodes) {
      // Decided once, on the first guess, so that every mesh has the same NLP.
      node_only = nlp->state_only_path_constraints(x0.data());
      for (const auto& phase : node_only)
        for (bool b : phase) sum.node_only_path_constraints += b;
      if (sum.node_only_path_constraints > 0) nlp = std::make_unique<Transcription>(problem, mesh, node_only);
    }
  } catch (const std::invalid_argument& e) {
    return finish(Status::kInvalidInput, e.what());
  }

  sum.threads = resolve_thread_count(options.threads);
  // One pool (kept for this thread's next solve), and one timing of each
  // kind of evaluation, for every mesh's Ipopt solve (none on one thread).
  const std::shared_ptr<TaskPool> pool = sum.threads > 1 ? TaskPool::for_this_thread(sum.threads) : nullptr;
  direct_internal::EvaluationPools pools;
  pools.first.pool = pools.hessian.pool = pool.get();
  IpoptRun run;
  DirectOptions solve_options = options;
  // Multipliers of the previous mesh's solution, interpolated (none on the
  // first mesh).
  std::unique_ptr<direct_internal::WarmStart> warm;
  for (;;) {
    log_if(options.log, LogLevel::kDebug,
           "direct: solving on " + std::to_string(total_nodes(mesh)) + " nodes (" +
               std::to_string(nlp->num_variables()) + " variables, " +
               std::to_string(nlp->num_constraints()) + " constraints)");
    const bool restartable = !warm && options.barrier_restart_iterations > 0 &&
                             options.barrier_restart_iterations < options.max_iterations &&
                             !options.ipopt_string_options.count("mu_strategy") &&
                             !options.ipopt_integer_options.count("max_iter");  // it would override the cap
    if (restartable) {
      // The adaptive μ rule for a few iterations, then the monotone one,
      // then the adaptive one with the whole budget (DirectOptions).
      DirectOptions attempt = solve_options;
      attempt.max_iterations = options.barrier_restart_iterations;
      for (int k = 0;; ++k) {
        run = direct_internal::run_ipopt(*nlp, x0, attempt, &pools);
        count_evaluations(run, &sum);
        // Any other end of the first attempt is the old path's end too
        // (the same iterates up to the cap).
        const bool again = (k == 0 && run.status == Status::kMaxIterations) ||
                           (k == 1 && run.status != Status::kConverged);
        if (!again) break;
        sum.iterations += run.iterations;
        ++sum.barrier_restarts;
        attempt = solve_options;
        if (k == 0) attempt.ipopt_string_options["mu_strategy"] = "monotone";
        log_if(options.log, LogLevel::kDebug,
               "direct: first mesh not converged in " + std::to_string(run.iterations) + " iterations (" +
                   run.ipopt_status + "); again with the " + (k == 0 ? "monotone" : "adaptive") +
                   " barrier rule");
      }
    } else {
      run = direct_internal::run_ipopt(*nlp, x0, solve_options, &pools, warm.get());
      count_evaluations(run, &sum);
    }
    const bool hessian_nan = run.status == Status::kNanDetected && run.hessian_failed;
    // (Not after the iteration limit: that is the caller's budget.)
    const bool failed = (run.status == Status::kInfeasible && options.retry_infeasible) ||
                        run.status == Status::kSolverFailure;
    if (solve_options.exact_hessian && (hessian_nan || (failed && sum.refinements == 0))) {
      // Either the AD Hessian of a problem function is not finite where its
      // values and first derivatives are, or Newton with the exact Hessian
      // lost its way from a poor first guess (Ipopt can then end in a
      // failed restoration): continue with Ipopt's quasi-Newton Hessian,
      // which is more forgiving far from the optimum (reported).
      sum.iterations += run.iterations;
      sum.hessian_fallback = true;
      sum.hessian_fallback_reason = hessian_nan ? "exact Hessian not finite"
                                                : "exact-Hessian solve ended " + to_string(run.status);
      solve_options.exact_hessian = false;
      log_if(options.log, LogLevel::kWarning,
             "direct: " + sum.hessian_fallback_reason + "; retrying with the limited-memory approximation");
      run = direct_internal::run_ipopt(*nlp, x0, solve_options, &pools);
      count_evaluations(run, &sum);
    }
    sum.iterations += run.iterations;
    sum.last_iterations = run.iterations;
    log_if(options.log, LogLevel::kDebug,
           "direct: mesh " + std::to_string(sum.refinements) + " solved in " +
               std::to_string(run.iterations) + " iterations (" + run.ipopt_status + ")");
    sum.ipopt_status = run.ipopt_status;
    sum.mesh_nodes = total_nodes(mesh);
    sum.variables = nlp->num_variables();
    sum.constraints = nlp->num_constraints();
    if (!run.has_solution || run.x.size() != nlp->num_variables()) {
      return finish(run.status, run.message);
    }
    sum.constraint_violation = violation(*nlp, run.x);
    double raw_error = 0.0;
    std::vector<Eigen::VectorXd> error;
    std::vector<std::vector<bool>> corner;
    {
      ScopeTimer timer(&sum.mesh_time_s);
      error = nlp->error_estimate(run.x.data(), &raw_error);
      if (options.corner_refinement) corner = nlp->junction_intervals(run.x.data(), options.active_tolerance);
    }
    const CornerSplit split = split_corners(*nlp, error, corner, options.corner_resolution);
    sum.error_estimate = split.judged_max;
    sum.corner_error_estimate = split.corner_max;
    sum.junction_intervals = split.junction_intervals;
    sum.mesh_converged = sum.error_estimate <= options.mesh_tolerance && !split.unresolved;
    fill_result(problem, *nlp, run, &result);
    if (run.status != Status::kConverged) return finish(run.status, run.message);
    if (!options.mesh_refinement || sum.mesh_converged) {
      return finish(Status::kConverged,
                    run.message + (options.mesh_refinement ? "; mesh error estimate met" : ""));
    }
    if (sum.refinements >= options.max_refinements) {
      return finish(Status::kMeshLimit,
                    (sum.error_estimate > options.mesh_tolerance
                         ? "mesh error estimate " + std::to_string(sum.error_estimate) + " above the target"
                         : std::string("path-constraint junctions not resolved to the corner resolution")) +
                        " after " + std::to_string(sum.refinements) + " refinements (max_refinements)");
    }
    ScopeTimer timer(&sum.mesh_time_s);  // to the end of this pass
    std::vector<Eigen::VectorXd> next =
        refine(*nlp, split.judged, options.mesh_tolerance, corner, options.corner_resolution);
    if (total_nodes(next) > options.max_nodes) {
      return finish(Status::kMeshLimit, "refinement needs " + std::to_string(total_nodes(next)) +
                                            " nodes, more than max_nodes = " +
                                            std::to_string(options.max_nodes));
    }
    auto finer = std::make_unique<Transcription>(problem, next, node_only);
    x0 = finer->interpolate_from(*nlp, run.x);
    warm = std::make_unique<direct_internal::WarmStart>(
        finer->interpolate_multipliers(*nlp, {run.lambda, run.z_lower, run.z_upper}));
    nlp = std::move(finer);
    mesh = std::move(next);
    ++sum.refinements;
  }
}

OcpTrajectory to_trajectory(const DirectResult& d) {
  OcpTrajectory tr;
  tr.event_times = d.event_times;
  tr.multipliers = d.nu;
  tr.max_abs_hamiltonian = NAN;
  tr.min_hamiltonian_curvature = NAN;
  for (const DirectPhaseTrajectory& p : d.phases) {
    PhaseTrajectory pt;
    pt.t = p.t;
    pt.x = p.x;
    pt.lambda = p.lambda;
    pt.u = p.u;
    pt.H = Eigen::VectorXd::Constant(p.t.size(), NAN);
    pt.Huu_min = Eigen::VectorXd::Constant(p.t.size(), NAN);
    tr.phases.push_back(std::move(pt));
  }
  return tr;
}

MpbvpSolution to_indirect_guess(const IndirectMpbvp& indirect, const DirectResult& direct) {
  const OcpProblem& problem = indirect.problem();
  const int N = problem.num_phases();
  if (static_cast<int>(direct.phases.size()) != N || direct.event_times.size() != N + 1 ||
      static_cast<int>(direct.nu.size()) != N + 1)
    throw std::invalid_argument("to_indirect_guess: the direct result has " +
                                std::to_string(direct.phases.size()) + " phases, the problem " +
                                std::to_string(N));
  MpbvpSolution s;
  s.phases.resize(N);
  for (int k = 0; k < N; ++k) {
    const DirectPhaseTrajectory& p = direct.phases[k];
    const ScaledPhase& sp = indirect.scaled_phase(k);
    const int n = problem.num_states(k);
    if (p.x.rows() != n || p.lambda.rows() != n || p.x.cols() != p.tau.size() ||
        p.lambda.cols() != p.tau.size())
      throw std::invalid_argument("to_indirect_guess: phase " + std::to_string(k) +
                                  " of the direct result does not fit the problem");
    s.phases[k].tau = p.tau;
    // y = (x̃, λ̃_p, λ̃); the parameter costates start at 0 (their
    // equations are linear in them: Newton settles them in one step).
    s.phases[k].y.setZero(indirect.dimension(k), p.tau.size());
    for (Eigen::Index i = 0; i < p.tau.size(); ++i) {
      s.phases[k].y.col(i).head(n) = p.x.col(i).cwiseQuotient(sp.state_scale());
      s.phases[k].y.col(i).tail(n) = sp.scaled_costate(p.lambda.col(i));
    }
  }
  s.parameters = Eigen::VectorXd::Zero(indirect.num_parameters());
  for (int e = 0; e <= N; ++e) {
    if (indirect.time_parameter(e) >= 0)
      s.parameters(indirect.time_parameter(e)) = direct.event_times(e) / problem.time_scale();
    const int nc = problem.event(e).num_constraints();
    if (direct.nu[e].size() != nc)
      throw std::invalid_argument("to_indirect_guess: event " + std::to_string(e) +
                                  " multipliers do not fit the problem");
    s.parameters.segment(indirect.multiplier_offset(e), nc) = direct.nu[e];
  }
  const std::vector<int> free = problem.free_parameters();
  if (direct.free_parameters.size() != static_cast<Eigen::Index>(free.size()))
    throw std::invalid_argument("to_indirect_guess: the direct result has " +
                                std::to_string(direct.free_parameters.size()) + " free parameters, the problem " +
                                std::to_string(free.size()));
  for (size_t j = 0; j < free.size(); ++j)
    s.parameters(indirect.free_parameter_index(static_cast<int>(j))) =
        direct.free_parameters(static_cast<Eigen::Index>(j)) / problem.parameter(free[j]).scale;
  const std::string why = s.check_shape(indirect);
  if (!why.empty()) throw std::invalid_argument("to_indirect_guess: " + why);
  return s;
}

}  // namespace libopt
