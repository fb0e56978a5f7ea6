// Names, option checks and reports of the one-call solve.
#include <sstream>

#include "libopt/solve.h"

#include <cmath>

namespace libopt {

std::string to_string(SolveMethod method) {
  switch (method) {
    case SolveMethod::kAuto: return "auto";
    case SolveMethod::kDirect: return "direct";
    case SolveMethod::kCollocation: return "collocation";
    case SolveMethod::kShooting: return "shooting";
    case SolveMethod::kDirectThenCollocation: return "direct_then_collocation";
    case SolveMethod::kDirectThenShooting: return "direct_then_shooting";
  }
  return "unknown";
}

bool parse_solve_method(const std::string& name, SolveMethod* method) {
  for (SolveMethod m : {SolveMethod::kAuto, SolveMethod::kDirect, SolveMethod::kCollocation, SolveMethod::kShooting,
                        SolveMethod::kDirectThenCollocation, SolveMethod::kDirectThenShooting})
    if (name == to_string(m)) {
      *method = m;
      return true;
    }
  if (name == "direct+indirect") {
    *method = SolveMethod::kDirectThenCollocation;
    return true;
  }
  return false;
}

bool SolveOptions::validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (guess_points < 2) return fail("guess_points must be at least 2");
  if (max_homotopy_steps < 1) return fail("max_homotopy_steps must be at least 1");
  for (double w : control_rate_weights)
    if (!(w > 0.0 && std::isfinite(w))) return fail("control_rate_weights must be positive and finite");
  std::string w;
#if __has_include("libopt/solvers/direct.h")
  if (!direct.validate(&w)) return fail("direct: " + w);
#endif
#if __has_include("libopt/solvers/collocation.h")
  if (!collocation.validate(&w)) return fail("collocation: " + w);
#endif
#if __has_include("libopt/solvers/shooting.h")
  if (!shooting.validate(&w)) return fail("shooting: " + w);
#endif
  if (!verify.validate(&w)) return fail("verify: " + w);
  return true;
}

int SolveResult::iterations() const {
  int n = 0;
  for (const SolveStep& s : steps) n += s.iterations;
  return n;
}
std::int64_t SolveResult::function_evaluations() const {
  std::int64_t n = 0;
  for (const SolveStep& s : steps) n += s.function_evaluations;
  return n;
}
std::int64_t SolveResult::jacobian_evaluations() const {
  std::int64_t n = 0;
  for (const SolveStep& s : steps) n += s.jacobian_evaluations;
  return n;
}
std::int64_t SolveResult::hessian_evaluations() const {
  std::int64_t n = 0;
  for (const SolveStep& s : steps) n += s.hessian_evaluations;
  return n;
}

std::string SolveResult::brief_report() const {
  std::ostringstream s;
  s << "solve: " << to_string(status) << " (" << (method.empty() ? "no solution" : method) << "), J = " << objective
    << ", " << (verified ? "verified" : "not verified") << ", " << steps.size() << " steps, " << iterations()
    << " iterations, " << wall_time_s << " s";
  return s.str();
}

std::string SolveResult::full_report() const {
  std::ostringstream s;
  s << "One-call solve\n"
    << "  status:     " << to_string(status) << "\n"
    << "  message:    " << message << "\n"
    << "  method:     " << method << "\n"
    << "  objective:  " << objective << "\n"
    << "  verified:   " << (verified ? "yes" : "no") << "\n"
    << "  wall time:  " << wall_time_s << " s\n"
    << "  steps:\n";
  for (const SolveStep& st : steps)
    s << "    " << st.method << ": " << to_string(st.status) << ", " << st.iterations << " iterations, "
      << st.function_evaluations << " f / " << st.jacobian_evaluations << " J / " << st.hessian_evaluations
      << " H evaluations, " << st.wall_time_s << " s" << (st.message.empty() ? "" : " — " + st.message) << "\n";
  s << "  verification:\n";
  for (const VerificationCheck& c : verification.checks)
    s << "    " << (c.passed ? "pass " : "FAIL ") << c.name << " = " << c.value << " (threshold " << c.threshold
      << "; " << c.detail << ")\n";
  return s.str();
}

Guess to_guess(const OcpProblem& problem, const SolveResult& result) {
  Guess g = to_guess(problem, result.trajectory);
  g.arcs = result.arcs;
  g.nlp = result.nlp;
  if (result.free_parameters.size()) g.free_parameters = result.free_parameters;
  return g;
}

}  // namespace libopt
