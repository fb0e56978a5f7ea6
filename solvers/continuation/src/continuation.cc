#include "libopt/solvers/continuation.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace libopt {
namespace {

// Secant predictor: extrapolate from (s0, a) and (s1, b) to s2, on b's mesh.
MpbvpSolution secant(const MpbvpSolution& a, double s0, const MpbvpSolution& b, double s1,
                     double s2) {
  MpbvpSolution out = b;
  const double w = (s2 - s1) / (s1 - s0);
  for (size_t k = 0; k < b.phases.size(); ++k) {
    auto& mesh = out.phases[k];
    for (Eigen::Index j = 0; j < mesh.tau.size(); ++j) {
      mesh.y.col(j) += w * (b.phases[k].y.col(j) - a.interpolate(static_cast<int>(k), mesh.tau(j)));
    }
  }
  out.parameters += w * (b.parameters - a.parameters);
  return out;
}

}  // namespace

bool ContinuationOptions::validate(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_step > 0)) return fail("min_step must be positive");
  if (!(initial_step >= min_step)) return fail("initial_step must be at least min_step");
  if (!(max_step >= initial_step)) return fail("max_step must be at least initial_step");
  if (!(growth >= 1.0)) return fail("growth must be at least 1");
  if (!(cut > 0.0 && cut < 1.0)) return fail("cut must lie in (0, 1)");
  if (max_steps < 1) return fail("max_steps must be positive");
  return true;
}

std::string ContinuationSummary::brief_report() const {
  std::ostringstream s;
  s << "continuation: " << to_string(status) << ", reached s = " << s_reached << " in "
    << accepted_steps << " steps (" << rejected_steps << " rejected), " << corrector_iterations
    << " corrector iterations, " << wall_time_s << " s";
  return s.str();
}

ContinuationResult continue_solution(const MpbvpFamily& family, const Corrector& corrector,
                                     const MpbvpSolution& start, double s_start, double s_end,
                                     const ContinuationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ContinuationResult result;
  ContinuationSummary& sum = result.summary;
  auto finish = [&](Status st, std::string message) {
    sum.status = st;
    sum.message = std::move(message);
    sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  std::string why;
  if (!options.validate(&why)) return finish(Status::kInvalidInput, "invalid options: " + why);
  if (!std::isfinite(s_start) || !std::isfinite(s_end))
    return finish(Status::kInvalidInput, "s_start and s_end must be finite");

  // Converge the start point itself.
  sum.s_reached = s_start;
  std::shared_ptr<const Mpbvp> problem = family(s_start);
  CorrectorResult c = corrector(*problem, start);
  sum.corrector_iterations += c.iterations;
  if (c.status != Status::kConverged) {
    result.solution = c.solution;
    return finish(c.status, "the start problem (s = " + std::to_string(s_start) +
                                ") did not converge: " + c.message);
  }
  result.solution = c.solution;
  if (options.progress &&
      !options.progress({s_start, 0.0, true, c.iterations, c.message, &result.solution}))
    return finish(Status::kUserAbort, "stopped by the progress callback");

  const double direction = s_end >= s_start ? 1.0 : -1.0;
  double s = s_start, step = options.initial_step;
  bool have_previous = false;
  MpbvpSolution previous;
  double s_previous = s_start;
  std::string last_failure;
  for (int tries = 0; direction * (s_end - s) > 1e-15; ++tries) {
    if (tries >= options.max_steps)
      return finish(Status::kMaxIterations, "no arrival after " + std::to_string(tries) +
                                                " continuation steps; reached s = " + std::to_string(s));
    step = std::min(step, std::abs(s_end - s));
    const double s_try = s + direction * step;
    const MpbvpSolution guess = (options.secant_predictor && have_previous)
                                    ? secant(previous, s_previous, result.solution, s, s_try)
                                    : result.solution;
    problem = family(s_try);
    c = corrector(*problem, guess);
    sum.corrector_iterations += c.iterations;
    const bool ok = c.status == Status::kConverged;
    if (options.progress &&
        !options.progress({s_try, step, ok, c.iterations, c.message, ok ? &c.solution : nullptr}))
      return finish(Status::kUserAbort, "stopped by the progress callback at s = " + std::to_string(s));
    if (ok) {
      ++sum.accepted_steps;
      previous = std::move(result.solution);
      s_previous = s;
      have_previous = true;
      result.solution = std::move(c.solution);
      s = s_try;
      sum.s_reached = s;
      if (c.iterations <= options.easy_iterations) step = std::min(step * options.growth, options.max_step);
    } else {
      ++sum.rejected_steps;
      last_failure = c.message;
      step *= options.cut;
      if (step < options.min_step) {
        std::ostringstream m;
        m << "step fell below min_step = " << options.min_step << " at s = " << s
          << " (target " << s_end << "); last corrector failure: " << last_failure;
        return finish(Status::kStepUnderflow, m.str());
      }
    }
  }
  return finish(Status::kConverged, "reached s = " + std::to_string(s_end));
}

}  // namespace libopt
