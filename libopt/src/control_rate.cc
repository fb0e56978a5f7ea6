// A control made a state driven by its rate (see control_rate.h).
#include "libopt/control_rate.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>
#include <vector>

namespace libopt {

namespace {

class ControlRatePhase final : public PhaseModel {
 public:
  ControlRatePhase(std::shared_ptr<const PhaseModel> base, int control, double weight)
      : base_(std::move(base)), c_(control), weight_(weight) {}

  int num_states() const override { return base_->num_states() + 1; }
  int num_controls() const override { return base_->num_controls(); }
  int num_path_constraints() const override { return base_->num_path_constraints(); }
  bool has_running_cost() const override { return true; }
  // The indirect path does not use this phase (its control is the rate).
  bool control_guess(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                     Eigen::VectorXd&) const override {
    return false;
  }

  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& xa, const Eigen::Ref<const Eigen::VectorXd>& ua,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order, PhaseVariables vars,
                const PhaseWeights* weights, PhaseEvaluation* out) const override {
    const int n = base_->num_states(), m = base_->num_controls(), np = static_cast<int>(p.size());
    const double w = ua(c_);
    Eigen::VectorXd u = ua;
    u(c_) = xa(n);
    // The base is differentiated in (x, u, t, p) whenever the rate phase is
    // differentiated at all: u_c is a state of this phase.
    const bool all = vars == PhaseVariables::kAll;
    const PhaseVariables base_vars = order == DerivativeOrder::kValue ? vars : PhaseVariables::kAll;
    PhaseWeights bw;
    const PhaseWeights* bwp = nullptr;
    if (weights) {
      bw.running_cost = weights->running_cost;
      if (weights->dynamics.size()) bw.dynamics = weights->dynamics.head(n);
      bw.path_constraints = weights->path_constraints;
      bwp = &bw;
    }
    PhaseEvaluation b;
    base_->evaluate(t, xa.head(n), u, p, order, base_vars, bwp, &b);
    out->f.resize(n + 1);
    out->f.head(n) = b.f;
    out->f(n) = w;
    out->L = b.L + weight_ * w * w;
    out->g = b.g;
    if (order != DerivativeOrder::kValue) {
      // Column of each base variable (x, u, t, p) in this phase's variables.
      const int nb = n + m + 1 + np;
      std::vector<int> col(nb, -1);
      int wcol = 0;
      if (all) {
        for (int i = 0; i < n; ++i) col[i] = i;
        col[n + c_] = n;
        for (int j = 0; j < m; ++j)
          if (j != c_) col[n + j] = n + 1 + j;
        for (int i = n + m; i < nb; ++i) col[i] = i + 1;
        wcol = n + 1 + c_;
      } else {
        for (int j = 0; j < m; ++j)
          if (j != c_) col[n + j] = j;
        wcol = c_;
      }
      const int na = all ? nb + 1 : m;
      out->df.setZero(n + 1, na);
      out->dL.setZero(na);
      out->dg.setZero(b.g.size(), na);
      for (int i = 0; i < nb; ++i) {
        if (col[i] < 0) continue;
        out->df.col(col[i]).head(n) = b.df.col(i);
        if (b.dL.size()) out->dL(col[i]) = b.dL(i);
        if (b.dg.cols()) out->dg.col(col[i]) = b.dg.col(i);
      }
      out->df(n, wcol) = 1.0;
      out->dL(wcol) += 2.0 * weight_ * w;
      if (order == DerivativeOrder::kSecond) {
        out->hessian.setZero(na, na);
        for (int i = 0; i < nb; ++i) {
          if (col[i] < 0) continue;
          for (int j = 0; j < nb; ++j)
            if (col[j] >= 0) out->hessian(col[i], col[j]) = b.hessian(i, j);
        }
        if (weights) out->hessian(wcol, wcol) += 2.0 * weight_ * weights->running_cost;
      }
    }
    out->finite = b.finite && std::isfinite(w) && std::isfinite(out->L);
  }

 private:
  std::shared_ptr<const PhaseModel> base_;
  int c_;
  double weight_;
};

}  // namespace

std::shared_ptr<const PhaseModel> make_control_rate_phase(std::shared_ptr<const PhaseModel> base, int control,
                                                          double weight) {
  if (!base) throw std::invalid_argument("make_control_rate_phase: no phase model");
  if (control < 0 || control >= base->num_controls())
    throw std::invalid_argument("make_control_rate_phase: control " + std::to_string(control) +
                                " out of range (the phase has " + std::to_string(base->num_controls()) + ")");
  if (!(weight >= 0.0) || !std::isfinite(weight))
    throw std::invalid_argument("make_control_rate_phase: the weight must be finite and non-negative");
  return std::make_shared<ControlRatePhase>(std::move(base), control, weight);
}

PhaseOptions control_rate_options(PhaseOptions o, int n, int c) {
  auto grow = [n](Eigen::VectorXd v, double fill, double last) {
    if (v.size() == 0) v = Eigen::VectorXd::Constant(n, fill);
    v.conservativeResize(n + 1);
    v(n) = last;
    return v;
  };
  const double lo = c < o.control_lower.size() ? o.control_lower(c) : -INFINITY;
  const double hi = c < o.control_upper.size() ? o.control_upper(c) : INFINITY;
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  o.state_scale = grow(o.state_scale, 1.0, std::isfinite(magnitude) && magnitude > 0 ? magnitude : 1.0);
  if (o.state_lower.size() || std::isfinite(lo)) o.state_lower = grow(o.state_lower, -INFINITY, lo);
  if (o.state_upper.size() || std::isfinite(hi)) o.state_upper = grow(o.state_upper, INFINITY, hi);
  if (c < o.control_lower.size()) o.control_lower(c) = -INFINITY;
  if (c < o.control_upper.size()) o.control_upper(c) = INFINITY;
  const std::string name = c < static_cast<int>(o.control_names.size()) ? o.control_names[c] : "u" + std::to_string(c);
  if (!o.state_names.empty()) o.state_names.push_back(name);
  if (c < static_cast<int>(o.control_names.size())) o.control_names[c] = "d" + name + "/dt";
  // The rate is no angle even where the control was.
  if (c < static_cast<int>(o.angle_controls.size())) o.angle_controls[c] = false;
  return o;
}

namespace {

void check_controls(const OcpProblem& problem, const std::vector<int>& control, const char* who) {
  if (static_cast<int>(control.size()) != problem.num_phases())
    throw std::invalid_argument(std::string(who) + ": one control index per phase expected (-1: none), got " +
                                std::to_string(control.size()) + " for " + std::to_string(problem.num_phases()) +
                                " phases");
  for (int k = 0; k < problem.num_phases(); ++k)
    if (control[k] >= problem.num_controls(k) || control[k] < -1)
      throw std::invalid_argument(std::string(who) + ": phase " + std::to_string(k) + " has no control " +
                                  std::to_string(control[k]));
}

}  // namespace

OcpProblem with_control_rates(const OcpProblem& problem, const std::vector<int>& control, double weight) {
  check_controls(problem, control, "with_control_rates");
  OcpProblem out;
  out.set_time_scale(problem.time_scale());
  out.set_cost_scale(problem.cost_scale());
  for (int i = 0; i < problem.num_parameters(); ++i) out.add_parameter(problem.parameter(i));
  for (int i = 0; i < problem.num_parameters(); ++i) out.set_parameter_value(i, problem.parameters()(i));
  for (int k = 0; k < problem.num_phases(); ++k) {
    if (control[k] < 0) {
      out.add_phase(problem.phase_model(k), problem.phase_options(k));
      continue;
    }
    out.add_phase(make_control_rate_phase(problem.phase_model(k), control[k], weight),
                  control_rate_options(problem.phase_options(k), problem.num_states(k), control[k]));
  }
  for (int e = 0; e < problem.num_events(); ++e)
    out.set_event(e, problem.event_model(e), problem.event_time(e), problem.event_options(e));
  return out;
}

Guess to_control_rate_guess(const OcpProblem& problem, const std::vector<int>& control, const Guess& guess) {
  check_controls(problem, control, "to_control_rate_guess");
  if (static_cast<int>(guess.phases.size()) != problem.num_phases())
    throw std::invalid_argument("to_control_rate_guess: the guess has " + std::to_string(guess.phases.size()) +
                                " phases, the problem " + std::to_string(problem.num_phases()));
  Guess out = guess;
  out.nu.clear();
  out.nlp = NlpWarmStart{};
  for (int k = 0; k < problem.num_phases(); ++k) {
    GuessPhase& p = out.phases[k];
    p.lambda.resize(0, 0);
    const int c = control[k];
    if (c < 0) continue;
    if (p.u.rows() != problem.num_controls(k) || p.u.cols() != p.num_points())
      throw std::invalid_argument("to_control_rate_guess: phase " + std::to_string(k) +
                                  " of the guess has no controls to make a state of");
    const int M = p.num_points();
    const Eigen::RowVectorXd raw = p.u.row(c);
    Eigen::RowVectorXd smooth = raw;
    for (int j = 1; j + 1 < M; ++j) smooth(j) = 0.25 * raw(j - 1) + 0.5 * raw(j) + 0.25 * raw(j + 1);
    // The rate by differences in the phase's own time (τ when no times).
    const Eigen::VectorXd tau = guess.phase_tau(k);
    double duration = 1.0;
    if (p.t.size() == M && M > 1) duration = p.t(M - 1) - p.t(0);
    else if (guess.event_times.size() == problem.num_events())
      duration = guess.event_times(k + 1) - guess.event_times(k);
    else
      duration = problem.event_time(k + 1).value - problem.event_time(k).value;
    Eigen::RowVectorXd rate = Eigen::RowVectorXd::Zero(M);
    for (int j = 0; j + 1 < M; ++j) {
      const double dt = (tau(j + 1) - tau(j)) * duration;
      rate(j) = dt > 0 ? (smooth(j + 1) - smooth(j)) / dt : 0.0;
    }
    if (M > 1) rate(M - 1) = rate(M - 2);
    Eigen::MatrixXd x(p.x.rows() + 1, M);
    x << p.x, smooth;
    p.x = std::move(x);
    p.u.row(c) = rate;
  }
  return out;
}

OcpTrajectory from_control_rates(const OcpProblem& problem, const std::vector<int>& control,
                                 const OcpTrajectory& rate_form) {
  check_controls(problem, control, "from_control_rates");
  OcpTrajectory out = rate_form;
  for (int k = 0; k < problem.num_phases() && k < static_cast<int>(out.phases.size()); ++k) {
    PhaseTrajectory& p = out.phases[k];
    const int n = problem.num_states(k), c = control[k];
    if (c < 0 || p.x.rows() != n + 1) continue;
    p.u.row(c) = p.x.row(n);
    p.x.conservativeResize(n, Eigen::NoChange);
    if (p.lambda.rows() == n + 1) p.lambda.conservativeResize(n, Eigen::NoChange);
    p.H.resize(0);
    p.Huu_min.resize(0);
  }
  return out;
}

}  // namespace libopt
