#include "libopt/solvers/shooting.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

#include "segment_integrator.h"
#include "libopt/solvers/task_pool.h"
#include "segment_pool.h"
#include "shooting_system.h"

namespace libopt {
namespace {

using shooting::SegmentFailure;
using shooting::SegmentPool;
using shooting::ShootingSystem;

int resolve_threads(const ShootingOptions& options, int segments) {
  return std::max(1, std::min(resolve_thread_count(options.threads), segments));
}

}  // namespace

std::string to_string(ShootingIntegrator integrator) {
  return integrator == ShootingIntegrator::kAdams ? "adams" : "bdf";
}

bool ShootingOptions::validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (segments_per_phase < 1) return fail("segments_per_phase must be at least 1");
  if (segments_per_phase > 100000) return fail("segments_per_phase must be at most 100000");
  if (threads < 0 || threads > 1024)
    return fail("threads must lie in [0, 1024] (0: one per hardware thread)");
  if (integrator != ShootingIntegrator::kAdams && integrator != ShootingIntegrator::kBdf)
    return fail("integrator must be kAdams or kBdf");
  if (!(rtol > 0 && rtol < 1)) return fail("rtol must lie in (0, 1)");
  if (!(atol > 0 && std::isfinite(atol))) return fail("atol must be positive and finite");
  if (max_steps < 1) return fail("max_steps must be at least 1");
  if (!(blow_up_bound > 0)) return fail("blow_up_bound must be positive");
  if (output_points_per_segment < 2) return fail("output_points_per_segment must be at least 2");
  if (!(residual_tolerance > 0)) return fail("residual_tolerance must be positive");
  if (newton.max_iterations < 1) return fail("newton.max_iterations must be positive");
  if (!(newton.tolerance > 0)) return fail("newton.tolerance must be positive");
  if (!(newton.min_damping > 0 && newton.min_damping <= 1))
    return fail("newton.min_damping must lie in (0, 1]");
  return true;
}

std::string ShootingSummary::brief_report() const {
  std::ostringstream s;
  s << "shooting: " << to_string(status) << ", " << segments << " segments on " << threads
    << " thread" << (threads == 1 ? "" : "s") << ", " << iterations << " Newton iterations, ";
  // The residuals are measured on a returned trajectory only.
  if (status == Status::kConverged || status == Status::kUnverified)
    s << "boundary " << boundary_residual << ", matching " << matching_residual << ", ";
  if (failed_segment >= 0)
    s << "failed in segment " << failed_segment << " of phase " << failed_phase << ", ";
  s << wall_time_s << " s";
  return s.str();
}

std::string ShootingSummary::full_report() const {
  std::ostringstream s;
  s << brief_report() << "\n  message: " << message << "\n  unknowns: " << unknowns
    << ", residual evaluations: " << residual_evaluations
    << ", Jacobian evaluations: " << jacobian_evaluations
    << "\n  rhs evaluations: " << rhs_evaluations << ", integration steps: " << integration_steps;
  if (failed_segment >= 0)
    s << "\n  failed: segment " << failed_segment << " of phase " << failed_phase << ", tau in ["
      << failed_tau_begin << ", " << failed_tau_end << "], stopped at tau = " << failed_tau
      << ": " << failure_reason;
  return s.str();
}

SegmentIntegration integrate_segment(const Mpbvp& problem, int phase, double tau_begin,
                                     double tau_end, const Eigen::VectorXd& y_begin,
                                     const Eigen::VectorXd& parameters,
                                     const ShootingOptions& options, bool sensitivities) {
  SegmentIntegration result;
  std::string why;
  if (!options.validate(&why)) {
    result.status = Status::kInvalidInput;
    result.message = "invalid options: " + why;
    return result;
  }
  if (phase < 0 || phase >= problem.num_phases() || y_begin.size() != problem.dimension(phase) ||
      parameters.size() != problem.num_parameters() || !(tau_end > tau_begin)) {
    result.status = Status::kInvalidInput;
    result.message = "integrate_segment: phase, y_begin or parameters do not fit the problem, "
                     "or tau_end <= tau_begin";
    return result;
  }
  SegmentPool pool(1);  // for its SUNContext
  shooting::SegmentOutcome outcome;
  shooting::SegmentRequest request;
  request.phase = phase;
  request.tau_begin = tau_begin;
  request.tau_end = tau_end;
  request.y_begin = &y_begin;
  request.parameters = &parameters;
  request.sensitivities = sensitivities;
  pool.run(1, [&](SUNContext context, int) {
    outcome = shooting::integrate(context, problem, request, options);
  });
  result.status = outcome.status;
  result.message = outcome.status == Status::kConverged ? "integrated" : outcome.why;
  result.failure_tau = outcome.tau_failure;
  result.y_end = std::move(outcome.y_end);
  result.d_start = std::move(outcome.d_start);
  result.d_parameters = std::move(outcome.d_parameters);
  result.rhs_evaluations = outcome.rhs_evaluations;
  result.steps = outcome.steps;
  return result;
}

ShootingResult solve_shooting(const Mpbvp& problem, const MpbvpSolution& guess,
                              const ShootingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ShootingResult result;
  ShootingSummary& sum = result.summary;
  auto finish = [&](Status status, std::string message) {
    sum.status = status;
    sum.message = std::move(message);
    sum.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  std::string why;
  if (!options.validate(&why)) return finish(Status::kInvalidInput, "invalid options: " + why);
  for (int k = 0; k < problem.num_phases(); ++k)
    if (problem.dimension(k) < 1)
      return finish(Status::kInvalidInput,
                    "phase " + std::to_string(k) + " has no unknowns (dimension 0)");
  why = guess.check_shape(problem);
  if (!why.empty()) return finish(Status::kInvalidInput, "invalid guess: " + why);

  try {
    sum.segments = problem.num_phases() * options.segments_per_phase;
    sum.threads = resolve_threads(options, sum.segments);
    SegmentPool pool(sum.threads);
    ShootingSystem system(problem, options, pool);
    sum.unknowns = system.size();
    Eigen::VectorXd z = system.pack(guess);
    const NewtonSummary ns = solve_newton(system, z, options.newton);
    sum.iterations = ns.iterations;
    sum.residual_evaluations = ns.residual_evaluations;
    sum.jacobian_evaluations = ns.jacobian_evaluations;
    auto note_failure = [&](const SegmentFailure& f) {
      sum.failed_phase = f.phase;
      sum.failed_segment = f.segment;
      sum.failed_tau_begin = f.tau_begin;
      sum.failed_tau_end = f.tau_end;
      sum.failed_tau = f.tau;
      sum.failure_reason = f.why;
    };
    auto counters = [&] {
      sum.rhs_evaluations = system.rhs_evaluations();
      sum.integration_steps = system.integration_steps();
    };

    if (ns.status != Status::kConverged) {
      result.solution = system.segment_starts(z);
      counters();
      // Newton stops at once when the Jacobian cannot be evaluated: that
      // evaluation's failure is the cause, with its own status.
      if ((ns.status == Status::kNanDetected || ns.status == Status::kEvaluationFailure) &&
          system.last_evaluation_was_jacobian() && system.last_failure()) {
        const SegmentFailure& f = *system.last_failure();
        if (f.segment >= 0) note_failure(f);
        return finish(f.status, "Newton iteration " + std::to_string(ns.iterations - 1) + ": " +
                                    f.describe());
      }
      std::string message = ns.message;
      if (ns.iterations > 0 && std::isfinite(ns.residual_norm)) {
        std::ostringstream r;
        r << "; max |F| = " << ns.residual_norm << " at the last Jacobian evaluation";
        message += r.str();
      }
      if (system.last_failure())
        message += " (the last rejected trial point: " + system.last_failure()->describe() + ")";
      return finish(ns.status, message);
    }

    double matching = 0.0, boundary = 0.0;
    if (!system.solution(z, result.solution, &matching, &boundary, &why)) {
      result.solution = system.segment_starts(z);
      counters();
      if (system.last_failure()) {
        const SegmentFailure& f = *system.last_failure();
        if (f.segment >= 0) note_failure(f);
        return finish(f.status, "at the converged point: " + f.describe());
      }
      return finish(Status::kSolverFailure, "at the converged point: " + why);
    }
    counters();
    sum.matching_residual = matching;
    sum.boundary_residual = boundary;
    const double worst = std::max(matching, boundary);
    std::ostringstream m;
    m << "Newton converged in " << ns.iterations << " iterations (correction "
      << ns.correction_norm << "); max residual " << worst;
    if (!(worst <= options.residual_tolerance)) {
      m << " exceeds residual_tolerance = " << options.residual_tolerance;
      return finish(Status::kUnverified, m.str());
    }
    return finish(Status::kConverged, m.str());
  } catch (const std::exception& e) {
    return finish(Status::kSolverFailure, std::string("exception: ") + e.what());
  }
}

}  // namespace libopt
