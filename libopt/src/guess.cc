#include "libopt/guess.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace libopt {

std::string to_string(ArcKind kind) {
  switch (kind) {
    case ArcKind::kLowerBound: return "lower_bound";
    case ArcKind::kUpperBound: return "upper_bound";
    case ArcKind::kInterior: return "interior";
    case ArcKind::kSingular: return "singular";
  }
  return "unknown";
}

bool Guess::has_costates() const {
  if (phases.empty()) return false;
  for (const GuessPhase& p : phases)
    if (p.lambda.cols() != p.x.cols() || p.lambda.rows() != p.x.rows()) return false;
  return true;
}

bool Guess::has_controls() const {
  if (phases.empty()) return false;
  for (const GuessPhase& p : phases)
    if (p.u.cols() != p.x.cols()) return false;
  return true;
}

namespace {

bool increasing(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 1; i < v.size(); ++i)
    if (!(v(i) > v(i - 1))) return false;
  return v.allFinite();
}

}  // namespace

std::string Guess::validate(const OcpProblem& problem) const {
  const int N = problem.num_phases();
  if (static_cast<int>(phases.size()) != N)
    return "the guess has " + std::to_string(phases.size()) + " phases, the problem " +
           std::to_string(N);
  for (int k = 0; k < N; ++k) {
    const GuessPhase& p = phases[k];
    const std::string where = "guess phase " + std::to_string(k) + ": ";
    const int n = problem.num_states(k), m = problem.num_controls(k);
    const Eigen::Index P = p.x.cols();
    if (P < 2) return where + "needs at least two points";
    if (p.x.rows() != n)
      return where + "x has " + std::to_string(p.x.rows()) + " rows, the phase " +
             std::to_string(n) + " states";
    if (p.t.size() == 0) {
      if (p.tau.size() != P) return where + "give t or tau, one entry per point";
      if (!increasing(p.tau) || std::abs(p.tau(0)) > 1e-12 || std::abs(p.tau(P - 1) - 1.0) > 1e-12)
        return where + "tau must increase from 0 to 1";
    } else {
      if (p.t.size() != P) return where + "t must have one entry per point";
      if (!increasing(p.t)) return where + "t must increase and be finite";
    }
    if (!p.x.allFinite()) return where + "x contains NaN or Inf";
    if (p.u.size() && (p.u.rows() != m || p.u.cols() != P))
      return where + "u must be " + std::to_string(m) + " x " + std::to_string(P);
    if (p.u.size() && !p.u.allFinite()) return where + "u contains NaN or Inf";
    if (p.lambda.size() && (p.lambda.rows() != n || p.lambda.cols() != P))
      return where + "lambda must be " + std::to_string(n) + " x " + std::to_string(P);
    if (p.lambda.size() && !p.lambda.allFinite()) return where + "lambda contains NaN or Inf";
  }
  if (event_times.size()) {
    if (event_times.size() != problem.num_events())
      return "event_times must have one entry per event (" + std::to_string(problem.num_events()) +
             ")";
    if (!event_times.allFinite()) return "event_times contain NaN or Inf";
    for (Eigen::Index e = 1; e < event_times.size(); ++e)
      if (event_times(e) < event_times(e - 1)) return "event_times must not decrease";
  }
  if (!nu.empty()) {
    if (static_cast<int>(nu.size()) != problem.num_events()) return "nu must have one vector per event";
    for (int e = 0; e < problem.num_events(); ++e)
      if (nu[e].size() != problem.event(e).num_constraints() || !nu[e].allFinite())
        return "nu of event " + std::to_string(e) + " must have " +
               std::to_string(problem.event(e).num_constraints()) + " finite entries";
  }
  const std::vector<int> free = problem.free_parameters();
  if (free_parameters.size() && free_parameters.size() != static_cast<Eigen::Index>(free.size()))
    return "free_parameters must have one entry per free parameter (" +
           std::to_string(free.size()) + ")";
  if (!free_parameters.allFinite()) return "free_parameters contain NaN or Inf";
  return "";
}

Eigen::VectorXd Guess::phase_tau(int k) const {
  const GuessPhase& p = phases.at(k);
  if (p.t.size() == 0) return p.tau;
  const double a = p.t(0), b = p.t(p.t.size() - 1);
  return ((p.t.array() - a) / (b - a)).matrix();
}

std::vector<StateGuess> Guess::state_guesses() const {
  std::vector<StateGuess> out;
  for (int k = 0; k < static_cast<int>(phases.size()); ++k) {
    StateGuess s;
    s.tau = phase_tau(k);
    s.x = phases[k].x;
    s.u = phases[k].u;
    out.push_back(std::move(s));
  }
  return out;
}

OcpProblem Guess::apply_to(const OcpProblem& problem) const {
  OcpProblem out = problem;
  for (int e = 0; e < problem.num_events() && e < event_times.size(); ++e) {
    EventTime time = problem.event_time(e);
    if (!time.free) continue;
    time.value = std::min(std::max(event_times(e), time.lower), time.upper);
    out.set_event_time(e, time);
  }
  const std::vector<int> free = problem.free_parameters();
  // Clamped into the bounds like the times: a solver's value at a bound may
  // lie outside it by its own tolerance (Ipopt relaxes bounds by 1e-8).
  for (size_t i = 0; i < free.size() && static_cast<Eigen::Index>(i) < free_parameters.size(); ++i) {
    const ParameterSpec& s = problem.parameter(free[i]);
    out.set_parameter_value(free[i], std::min(std::max(free_parameters(static_cast<Eigen::Index>(i)), s.lower), s.upper));
  }
  return out;
}

Guess to_guess(const OcpProblem& problem, const OcpTrajectory& trajectory) {
  if (static_cast<int>(trajectory.phases.size()) != problem.num_phases())
    throw std::invalid_argument("to_guess: the trajectory has " +
                                std::to_string(trajectory.phases.size()) + " phases, the problem " +
                                std::to_string(problem.num_phases()));
  Guess g;
  for (const PhaseTrajectory& p : trajectory.phases) {
    GuessPhase gp;
    // A phase of zero duration has no increasing time mesh: use τ.
    if (p.t.size() >= 2 && p.t(p.t.size() - 1) > p.t(0)) {
      gp.t = p.t;
    } else {
      gp.tau = Eigen::VectorXd::LinSpaced(p.x.cols(), 0.0, 1.0);
    }
    gp.x = p.x;
    if (p.u.cols() == p.x.cols() && p.u.allFinite()) gp.u = p.u;
    if (p.lambda.cols() == p.x.cols() && p.lambda.allFinite()) gp.lambda = p.lambda;
    g.phases.push_back(std::move(gp));
  }
  g.event_times = trajectory.event_times;
  // A phase that collapsed to zero length may end a rounding error before it
  // starts (a direct solution's t_{k+1} ≥ t_k holds to the NLP's tolerance):
  // keep the times non-decreasing so that the guess validates.
  for (Eigen::Index e = 1; e < g.event_times.size(); ++e)
    g.event_times(e) = std::max(g.event_times(e), g.event_times(e - 1));
  if (static_cast<int>(trajectory.nu.size()) == problem.num_events()) g.nu = trajectory.nu;
  const std::vector<int> free = problem.free_parameters();
  if (!free.empty() && trajectory.parameters.size() == problem.num_parameters()) {
    g.free_parameters.resize(static_cast<Eigen::Index>(free.size()));
    for (size_t i = 0; i < free.size(); ++i) g.free_parameters(i) = trajectory.parameters(free[i]);
  }
  return g;
}

}  // namespace libopt
