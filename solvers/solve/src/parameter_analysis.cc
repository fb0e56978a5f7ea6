// Free parameters at their bounds, and the perturbation check (see
// libopt/parameter_analysis.h).
#include "libopt/parameter_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace libopt {

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<HeldParameter> parameters_at_bounds(const OcpProblem& problem, double tolerance) {
  std::vector<HeldParameter> out;
  for (int i : problem.free_parameters()) {
    const ParameterSpec& s = problem.parameter(i);
    const double p = problem.parameters()(i);
    if (std::isfinite(s.lower) && (s.lower - p) / (1.0 + std::abs(s.lower)) > -tolerance)
      out.push_back({i, -1, s.lower});
    else if (std::isfinite(s.upper) && (p - s.upper) / (1.0 + std::abs(s.upper)) > -tolerance)
      out.push_back({i, 1, s.upper});
  }
  return out;
}

OcpProblem hold_parameters(const OcpProblem& problem, const std::vector<HeldParameter>& held) {
  OcpProblem out = problem;
  for (const HeldParameter& h : held) out.fix_parameter(h.index, h.value);
  return out;
}

Guess without_held(const OcpProblem& problem, const Guess& guess, const std::vector<HeldParameter>& held) {
  Guess out = guess;
  if (guess.free_parameters.size() == 0 || held.empty()) return out;
  const std::vector<int> free = problem.free_parameters();
  std::vector<double> kept;
  for (size_t j = 0; j < free.size() && static_cast<Eigen::Index>(j) < guess.free_parameters.size(); ++j) {
    const bool is_held = std::any_of(held.begin(), held.end(), [&](const HeldParameter& h) { return h.index == free[j]; });
    if (!is_held) kept.push_back(guess.free_parameters(static_cast<Eigen::Index>(j)));
  }
  out.free_parameters = Eigen::Map<const Eigen::VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
  return out;
}

std::string describe(const OcpProblem& problem, const std::vector<HeldParameter>& held) {
  std::string out;
  for (const HeldParameter& h : held)
    out += (out.empty() ? "" : "; ") + problem.parameter_name(h.index) + " held at its " +
           (h.side < 0 ? "lower" : "upper") + " bound " + fmt("%.10g", h.value);
  return out;
}

std::string PerturbationCheck::report() const {
  std::string out;
  for (const ParameterPerturbation& p : parameters) {
    out += (p.passed ? "pass " : "FAIL ") + p.name + (p.side ? (p.side < 0 ? " (at its lower bound)" : " (at its upper bound)") : "") +
           ": " + p.detail + "\n";
  }
  return out;
}

PerturbationCheck check_parameter_perturbations(const OcpProblem& problem, const SolveResult& optimum,
                                                const Eigen::VectorXd& gradient, const SolveOptions& options,
                                                const PerturbationOptions& perturbation) {
  const auto t0 = std::chrono::steady_clock::now();
  PerturbationCheck check;
  check.passed = true;
  OcpProblem at = problem;
  const std::vector<int> free = problem.free_parameters();
  if (optimum.free_parameters.size() != static_cast<Eigen::Index>(free.size()))
    throw std::invalid_argument("check_parameter_perturbations: the optimum has " +
                                std::to_string(optimum.free_parameters.size()) + " free-parameter values, the problem " +
                                std::to_string(free.size()) + " free parameters");
  for (size_t j = 0; j < free.size(); ++j) {
    const ParameterSpec& s = problem.parameter(free[j]);
    at.set_parameter_value(free[j], std::min(std::max(optimum.free_parameters(static_cast<Eigen::Index>(j)), s.lower), s.upper));
  }
  const std::vector<HeldParameter> held = parameters_at_bounds(at);
  const double J = optimum.objective;
  for (int i : free) {
    ParameterPerturbation pp;
    pp.index = i;
    pp.name = problem.parameter_name(i);
    for (const HeldParameter& h : held)
      if (h.index == i) pp.side = h.side;
    if (pp.side != 0) {
      if (gradient.size() != problem.num_parameters())
        throw std::invalid_argument("check_parameter_perturbations: " + pp.name +
                                    " is at a bound: give dJ/dp (one entry per parameter)");
      pp.gradient = gradient(i);
    }
    std::vector<HeldParameter> others;
    for (const HeldParameter& h : held)
      if (h.index != i) others.push_back(h);
    const OcpProblem base = hold_parameters(at, others);
    std::vector<double> remainder;  // per fraction, the largest |ΔJ − predicted|
    bool ok = true;
    std::string why;
    for (double f : perturbation.fractions) {
      double worst = 0.0;
      for (int dir : {-1, 1}) {
        if (pp.side != 0 && dir == pp.side) continue;  // outside the interval
        PerturbedSolve ps;
        ps.step = dir * f * problem.parameter(i).scale;
        OcpProblem fixed = base;
        fixed.fix_parameter(i, at.parameters()(i) + ps.step);
        const Guess guess = to_guess(fixed, optimum.trajectory);
        const SolveResult r = solve(fixed, options, &guess);
        ps.objective = r.objective;
        ps.change = r.objective - J;
        ps.predicted = pp.gradient * ps.step;
        ps.verified = r.verified;
        if (!r.verified) {
          ps.message = r.message;
          ok = false;
          why = "the solve at " + pp.name + " = " + fmt("%.10g", at.parameters()(i) + ps.step) + " is not verified: " + r.message;
        }
        // A minimum: no step may lower J (beyond the noise of the re-solves).
        if (ps.change < -perturbation.noise_floor * (std::abs(J) + 1.0) && ps.predicted >= 0.0) {
          ok = false;
          why = "J falls by " + fmt("%.3g", -ps.change) + " at step " + fmt("%.6g", ps.step) + ": not a minimum";
        }
        worst = std::max(worst, std::abs(ps.change - ps.predicted));
        pp.solves.push_back(ps);
      }
      remainder.push_back(worst);
    }
    const size_t n = remainder.size();
    const double floor = perturbation.noise_floor * (std::abs(J) + 1.0);
    std::string detail;
    for (size_t k = 0; k < pp.solves.size(); ++k)
      detail += (k ? ", " : "") + std::string("dJ(") + fmt("%+.4g", pp.solves[k].step) + ") = " +
                fmt("%.6g", pp.solves[k].change) + (pp.side ? " (predicted " + fmt("%.6g", pp.solves[k].predicted) + ")" : "");
    if (n >= 2 && remainder[n - 2] > 0.0 && remainder[n - 1] > 0.0) {
      pp.observed_order = std::log(remainder[n - 2] / remainder[n - 1]) /
                          std::log(perturbation.fractions[n - 2] / perturbation.fractions[n - 1]);
      detail += "; remainder order " + fmt("%.3f", pp.observed_order);
    }
    const bool order_ok = n >= 2 && (remainder[n - 1] <= floor || pp.observed_order >= perturbation.min_order);
    if (ok && !order_ok) why = "the remainder falls like delta^" + fmt("%.2f", pp.observed_order) + " (need " +
                               fmt("%.2f", perturbation.min_order) + "): J is not stationary to first order";
    pp.passed = ok && order_ok;
    pp.detail = detail + (pp.passed ? "" : "; " + why);
    check.passed = check.passed && pp.passed;
    check.parameters.push_back(std::move(pp));
  }
  check.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return check;
}

}  // namespace libopt
