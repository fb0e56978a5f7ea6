// The multi-arc formulation (see multi_arc.h).
#include "libopt/multi_arc.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "libopt/arc_structure.h"
#include "libopt/control_rate.h"
#include "libopt/event.h"
#include "libopt/scaling.h"
#include "libopt/switching.h"

namespace libopt {

namespace {

// ψ = x⁺ − x⁻ at a junction of two arcs of one phase.
struct Continuity {
  int n = 0;
  int num_constraints() const { return n; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < n; ++i) psi(i) = xp(i) - xm(i);
  }
};

bool is_bang(ArcKind k) { return k == ArcKind::kLowerBound || k == ArcKind::kUpperBound; }

// The control on its bound: du/dz = 0.
class BoundLaw final : public ControlLaw {
 public:
  BoundLaw(double value, int n, ArcKind kind) : value_(value), n_(n), kind_(kind) {}
  bool evaluate(double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u,
                Eigen::MatrixXd* du, std::string*) const override {
    u = Eigen::VectorXd::Constant(1, value_);
    if (du) du->setZero(1, 2 * n_ + 1);
    return true;
  }
  std::string name() const override { return kind_ == ArcKind::kLowerBound ? "lower bound" : "upper bound"; }

 private:
  double value_;
  int n_;
  ArcKind kind_;
};

// S̈ = A + B u (affine in u on an arc of order one); u_s = −A / B, and
// du_s/dv = −∇S̈(v, u_s) / B. Physical S̈ from the switching model, scaled
// arguments and derivatives for the MPBVP.
class SingularLaw final : public ControlLaw {
 public:
  SingularLaw(const OcpProblem& problem, int phase)
      : model_(problem.phase_model(phase)),
        switching_(dynamic_cast<const SwitchingModel*>(model_.get())),
        sp_(problem, phase),
        p_(problem.parameters()),
        lo_(problem.phase_options(phase).control_lower(0)),
        hi_(problem.phase_options(phase).control_upper(0)),
        T_(problem.time_scale()),
        J_(problem.cost_scale()) {}

  bool evaluate(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, Eigen::VectorXd& u,
                Eigen::MatrixXd* du, std::string* error) const override {
    const int n = sp_.num_states();
    double A = 0.0, B = 0.0;
    if (!affine(t, x, lambda, &A, &B, error)) return false;
    if (B == 0.0) {
      if (error)
        *error = "the control does not appear in the second time derivative of the switching function "
                 "(d/du S'' = 0): a singular arc of order 2 or more (chattering junctions, Fuller's "
                 "phenomenon), which the multi-arc formulation does not solve";
      return false;
    }
    const double us = -A / B;
    u = Eigen::VectorXd::Constant(1, us);
    if (!du) return true;
    // du_s/dz = −∂S̈(z, u_s)/∂z / B, z = (x̃, λ̃, t̃), by central differences
    // of the AD value of S̈ (a fourth derivative of the statement: a
    // further AD level is not worth its compile time; the MPBVP's solution
    // does not depend on it, only Newton's rate).
    du->resize(1, 2 * n + 1);
    Eigen::VectorXd z(2 * n + 1);
    z << x, lambda, t;
    for (int i = 0; i <= 2 * n; ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(z(i)));
      double s[2];
      for (int side = 0; side < 2; ++side) {
        Eigen::VectorXd w = z;
        w(i) += side ? h : -h;
        SwitchingValues v;
        if (!at(w(2 * n), w.head(n), w.segment(n, n), us, &v, error)) return false;
        s[side] = v.S2;
      }
      (*du)(0, i) = -(s[1] - s[0]) / (2.0 * h) / B;
    }
    return true;
  }
  // S̈ = A + B u in scaled units (T³/J) at (t̃, x̃, λ̃); B = 0 for an arc of order ≥ 2.
  bool affine(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, double* A, double* B,
              std::string* error) const {
    SwitchingValues a, b;
    if (!at(t, x, lambda, lo_, &a, error) || !at(t, x, lambda, hi_, &b, error)) return false;
    // An order-1 arc has B of the size of S̈; roundoff only when u is absent.
    const bool absent = !(std::abs(b.S2 - a.S2) > 1e-12 * (std::abs(a.S2) + std::abs(b.S2)));
    *B = absent ? 0.0 : (b.S2 - a.S2) / (hi_ - lo_);
    *A = a.S2 - *B * lo_;
    return true;
  }
  // Physical values at a scaled point, S̈ scaled to T³/J.
  bool at(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, double u, SwitchingValues* v,
          std::string* error) const {
    const Eigen::VectorXd xp = x.cwiseProduct(sp_.state_scale());
    const Eigen::VectorXd lp = sp_.physical_costate(lambda);
    if (!switching_->switching(0, lo_, hi_, T_ * t, xp, lp, Eigen::VectorXd::Constant(1, u),
                               ParameterOverride::active(p_), v, error))
      return false;
    v->S *= T_ / J_;
    v->S1 *= T_ * T_ / J_;
    v->S2 *= T_ * T_ * T_ / J_;
    return true;
  }
  std::string name() const override { return "singular"; }

 private:
  std::shared_ptr<const PhaseModel> model_;
  const SwitchingModel* switching_;
  ScaledPhase sp_;
  Eigen::VectorXd p_;
  double lo_, hi_, T_, J_;
};

// Linear interpolation of the columns of M at physical time s on mesh t.
Eigen::VectorXd interpolate(const Eigen::VectorXd& t, const Eigen::MatrixXd& M, double s) {
  const Eigen::Index N = t.size();
  if (s <= t(0)) return M.col(0);
  if (s >= t(N - 1)) return M.col(N - 1);
  Eigen::Index j = 0;
  while (j + 2 < N && t(j + 1) < s) ++j;
  const double h = t(j + 1) - t(j), w = h > 0 ? (s - t(j)) / h : 0.0;
  return (1.0 - w) * M.col(j) + w * M.col(j + 1);
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

std::vector<ArcPlan> arc_plans(const std::vector<Arc>& arcs, const OcpProblem& problem, std::string* why) {
  std::vector<ArcPlan> plans;
  for (int k = 0; k < problem.num_phases(); ++k) {
    ArcPlan plan;
    plan.phase = k;
    bool structured = false;
    for (const Arc& a : arcs) {
      if (a.phase != k) continue;
      if (!plan.kinds.empty() && a.control != plan.control) continue;
      if (plan.kinds.empty()) plan.control = a.control;
      if (!plan.kinds.empty()) plan.switching_times.push_back(a.t_begin);
      plan.kinds.push_back(a.kind);
      structured = structured || a.kind != ArcKind::kInterior;
    }
    if (!structured) continue;
    // A bound arc between two singular arcs is the direct solution's
    // chattering on one singular arc, not an arc of the optimum: merged.
    for (size_t i = 1; i + 1 < plan.kinds.size();) {
      if (plan.kinds[i - 1] == ArcKind::kSingular && plan.kinds[i + 1] == ArcKind::kSingular &&
          is_bang(plan.kinds[i])) {
        plan.kinds.erase(plan.kinds.begin() + static_cast<long>(i), plan.kinds.begin() + static_cast<long>(i) + 2);
        plan.switching_times.erase(plan.switching_times.begin() + static_cast<long>(i) - 1,
                                   plan.switching_times.begin() + static_cast<long>(i) + 1);
      } else {
        ++i;
      }
    }
    if (problem.num_controls(k) != 1) {
      if (why) *why += "phase " + std::to_string(k) + " has several controls (multi-arc needs one); ";
      continue;
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::vector<ArcPlan> bang_bang_plans(const std::vector<ArcPlan>& plans) {
  std::vector<ArcPlan> out = plans;
  bool changed = false;
  for (ArcPlan& plan : out) {
    for (size_t i = 1; i + 1 < plan.kinds.size();) {
      const ArcKind a = plan.kinds[i - 1], b = plan.kinds[i + 1];
      if (plan.kinds[i] == ArcKind::kSingular && is_bang(a) && is_bang(b) && a != b) {
        const double middle = 0.5 * (plan.switching_times[i - 1] + plan.switching_times[i]);
        plan.kinds.erase(plan.kinds.begin() + static_cast<long>(i));
        plan.switching_times.erase(plan.switching_times.begin() + static_cast<long>(i));
        plan.switching_times[i - 1] = middle;
        changed = true;
      } else {
        ++i;
      }
    }
  }
  if (!changed) out.clear();
  return out;
}

MultiArcProblem::MultiArcProblem(const OcpProblem& problem, std::vector<ArcPlan> plans)
    : original_(problem), plans_(std::move(plans)) {
  const std::string why = problem.validate();
  if (!why.empty()) throw std::invalid_argument("invalid problem: " + why);
  if (!problem.free_parameters().empty())
    throw std::invalid_argument("multi-arc: free static parameters are not supported (fix them first)");
  const int N = problem.num_phases();
  std::vector<const ArcPlan*> of_phase(N, nullptr);
  for (const ArcPlan& plan : plans_) {
    const std::string where = "multi-arc plan of phase " + std::to_string(plan.phase);
    if (plan.phase < 0 || plan.phase >= N) throw std::invalid_argument(where + ": no such phase");
    if (of_phase[plan.phase]) throw std::invalid_argument(where + ": two plans for one phase");
    of_phase[plan.phase] = &plan;
    if (plan.kinds.empty()) throw std::invalid_argument(where + ": no arcs");
    if (plan.switching_times.size() + 1 != plan.kinds.size())
      throw std::invalid_argument(where + ": one switching time between each two arcs");
    const PhaseOptions& o = problem.phase_options(plan.phase);
    if (problem.num_controls(plan.phase) != 1 || plan.control != 0)
      throw std::invalid_argument(where + ": the phase must have exactly one control");
    if (o.control_lower.size() != 1 || o.control_upper.size() != 1 || !std::isfinite(o.control_lower(0)) ||
        !std::isfinite(o.control_upper(0)) || !(o.control_lower(0) < o.control_upper(0)))
      throw std::invalid_argument(where + ": the control needs finite, distinct bounds");
    for (size_t i = 1; i < plan.switching_times.size(); ++i)
      if (!(plan.switching_times[i] > plan.switching_times[i - 1]))
        throw std::invalid_argument(where + ": switching times must increase");
    for (size_t i = 0; i < plan.kinds.size(); ++i) {
      if (plan.kinds[i] == ArcKind::kSingular &&
          !dynamic_cast<const SwitchingModel*>(problem.phase_model(plan.phase).get()))
        throw std::invalid_argument(where + ": a singular arc needs the phase stated with make_switching_phase() "
                                            "(libopt/switching.h), which derives the singular control by AD");
      if (i > 0 && plan.kinds[i] == plan.kinds[i - 1])
        throw std::invalid_argument(where + ": two consecutive arcs of one kind (merge them)");
    }
  }
  expanded_.set_time_scale(problem.time_scale());
  expanded_.set_cost_scale(problem.cost_scale());
  for (int i = 0; i < problem.num_parameters(); ++i) expanded_.add_parameter(problem.parameter(i));
  event_map_.assign(N + 1, 0);
  first_arc_.assign(N, 0);
  expanded_.set_event(0, problem.event_model(0), problem.event_time(0), problem.event_options(0));
  for (int k = 0; k < N; ++k) {
    const ArcPlan* plan = of_phase[k];
    const int count = plan ? static_cast<int>(plan->kinds.size()) : 1;
    first_arc_[k] = static_cast<int>(arcs_.size());
    for (int a = 0; a < count; ++a) {
      const ArcKind kind = plan ? plan->kinds[a] : ArcKind::kInterior;
      PhaseOptions o = problem.phase_options(k);
      if (plan) o.name = (o.name.empty() ? "phase " + std::to_string(k) : o.name) + ", arc " + std::to_string(a) + " (" +
                         arc_label(kind) + ")";
      const int index = expanded_.add_phase(problem.phase_model(k), o);
      arcs_.push_back({k, plan ? plan->control : -1, kind});
      if (a + 1 < count) {
        EventOptions eo;
        eo.name = o.name + " end (switch)";
        eo.constraint_scale = problem.state_scale(k);
        expanded_.set_event(index + 1, make_event(Continuity{problem.num_states(k)}),
                            EventTime::free_time(plan->switching_times[a]), eo);
      }
    }
    event_map_[k + 1] = static_cast<int>(arcs_.size());
    expanded_.set_event(event_map_[k + 1], problem.event_model(k + 1), problem.event_time(k + 1),
                        problem.event_options(k + 1));
  }
  const std::string ew = expanded_.validate();
  if (!ew.empty()) throw std::invalid_argument("multi-arc: the expanded problem is invalid: " + ew);
}

IndirectOptions MultiArcProblem::indirect_options(IndirectOptions base) const {
  base.control_laws.assign(arcs_.size(), nullptr);
  for (int a = 0; a < num_arcs(); ++a) {
    const ArcInfo& info = arcs_[a];
    if (info.control < 0 || info.kind == ArcKind::kInterior) continue;
    const PhaseOptions& o = original_.phase_options(info.phase);
    const int n = original_.num_states(info.phase);
    if (info.kind == ArcKind::kLowerBound)
      base.control_laws[a] = std::make_shared<BoundLaw>(o.control_lower(0), n, info.kind);
    else if (info.kind == ArcKind::kUpperBound)
      base.control_laws[a] = std::make_shared<BoundLaw>(o.control_upper(0), n, info.kind);
    else
      base.control_laws[a] = std::make_shared<SingularLaw>(expanded_, a);
  }
  return base;
}

OcpProblem MultiArcProblem::direct_problem(double rate_weight) const {
  if (!(rate_weight >= 0.0) || !std::isfinite(rate_weight))
    throw std::invalid_argument("multi-arc: the singular arcs' rate weight must be finite and non-negative");
  // Rebuilt rather than copied: OcpProblem has no setter for phase options.
  OcpProblem d;
  d.set_time_scale(expanded_.time_scale());
  d.set_cost_scale(expanded_.cost_scale());
  for (int i = 0; i < expanded_.num_parameters(); ++i) d.add_parameter(expanded_.parameter(i));
  d.set_event(0, expanded_.event_model(0), expanded_.event_time(0), expanded_.event_options(0));
  for (int a = 0; a < num_arcs(); ++a) {
    PhaseOptions o = expanded_.phase_options(a);
    if (arcs_[a].kind == ArcKind::kLowerBound) o.control_upper = o.control_lower;
    if (arcs_[a].kind == ArcKind::kUpperBound) o.control_lower = o.control_upper;
    if (arcs_[a].kind == ArcKind::kSingular && rate_weight > 0.0) {
      const int n = expanded_.num_states(a), c = arcs_[a].control;
      const double range = o.control_upper(c) - o.control_lower(c);
      // L = c w² with J̃ = ε ∫ (dũ/dt̃)² dt̃: c = ε J T / range².
      const double T = expanded_.time_scale(), J = expanded_.cost_scale();
      d.add_phase(make_control_rate_phase(expanded_.phase_model(a), c, rate_weight * J * T / (range * range)),
                  control_rate_options(o, n, c));
      d.set_event(a + 1, expanded_.event_model(a + 1), expanded_.event_time(a + 1), expanded_.event_options(a + 1));
      continue;
    }
    d.add_phase(expanded_.phase_model(a), o);
    d.set_event(a + 1, expanded_.event_model(a + 1), expanded_.event_time(a + 1), expanded_.event_options(a + 1));
  }
  return d;
}

OcpTrajectory MultiArcProblem::unregularised(const OcpTrajectory& r) const {
  // Only the regularised (singular) arcs carry the extra state; the others
  // pass through from_control_rates unchanged.
  std::vector<int> control(num_arcs(), -1);
  for (int a = 0; a < num_arcs(); ++a)
    if (arcs_[a].kind == ArcKind::kSingular) control[a] = arcs_[a].control;
  return from_control_rates(expanded_, control, r);
}

double MultiArcProblem::rate_penalty(const OcpTrajectory& r, double rate_weight) const {
  double total = 0.0;
  for (int a = 0; a < num_arcs() && a < static_cast<int>(r.phases.size()); ++a) {
    const PhaseTrajectory& p = r.phases[a];
    const int n = expanded_.num_states(a), c = arcs_[a].control;
    if (p.x.rows() != n + 1 || c < 0) continue;
    const PhaseOptions& o = expanded_.phase_options(a);
    const double range = o.control_upper(c) - o.control_lower(c);
    const double coefficient = rate_weight * expanded_.cost_scale() * expanded_.time_scale() / (range * range);
    for (Eigen::Index j = 0; j + 2 < p.t.size(); j += 2) {
      const double w0 = p.u(c, j), wm = p.u(c, j + 1), w1 = p.u(c, j + 2);
      total += coefficient * (p.t(j + 2) - p.t(j)) / 6.0 * (w0 * w0 + 4.0 * wm * wm + w1 * w1);
    }
  }
  return total;
}

Guess MultiArcProblem::split(const Guess& g) const {
  const std::string why = g.validate(original_);
  if (!why.empty()) throw std::invalid_argument("multi-arc: invalid guess: " + why);
  const int N = original_.num_phases();
  Eigen::VectorXd te(N + 1);
  for (int e = 0; e <= N; ++e) te(e) = g.event_times.size() ? g.event_times(e) : original_.event_time(e).value;
  Guess out;
  out.event_times.resize(expanded_.num_events());
  const bool with_nu = static_cast<int>(g.nu.size()) == original_.num_events();
  if (with_nu) out.nu.resize(expanded_.num_events());
  for (int e = 0; e <= N; ++e) {
    out.event_times(event_map_[e]) = te(e);
    if (with_nu) out.nu[event_map_[e]] = g.nu[e];
  }
  for (int k = 0; k < N; ++k) {
    const GuessPhase& p = g.phases[k];
    const Eigen::VectorXd tau = g.phase_tau(k);
    const Eigen::VectorXd t = p.t.size() ? p.t : Eigen::VectorXd(te(k) + tau.array() * (te(k + 1) - te(k)));
    const int first = first_arc_[k], last = k + 1 < N ? first_arc_[k + 1] : num_arcs();
    const ArcPlan* plan = nullptr;
    for (const ArcPlan& pl : plans_)
      if (pl.phase == k) plan = &pl;
    for (int a = first; a < last; ++a) {
      const double ta = a == first ? te(k) : plan->switching_times[a - first - 1];
      const double tb = a + 1 == last ? te(k + 1) : plan->switching_times[a - first];
      if (a > first) out.event_times(a) = ta;
      std::vector<double> times{ta};
      for (Eigen::Index j = 0; j < t.size(); ++j)
        if (t(j) > ta && t(j) < tb) times.push_back(t(j));
      times.push_back(tb);
      GuessPhase q;
      const int M = static_cast<int>(times.size());
      q.t = Eigen::Map<const Eigen::VectorXd>(times.data(), M);
      q.x.resize(p.x.rows(), M);
      if (p.u.cols()) q.u.resize(p.u.rows(), M);
      if (p.lambda.cols()) q.lambda.resize(p.lambda.rows(), M);
      for (int j = 0; j < M; ++j) {
        q.x.col(j) = interpolate(t, p.x, times[j]);
        if (p.u.cols()) q.u.col(j) = interpolate(t, p.u, times[j]);
        if (p.lambda.cols()) q.lambda.col(j) = interpolate(t, p.lambda, times[j]);
      }
      const PhaseOptions& o = original_.phase_options(k);
      if (q.u.cols() && arcs_[a].kind == ArcKind::kLowerBound) q.u.setConstant(o.control_lower(0));
      if (q.u.cols() && arcs_[a].kind == ArcKind::kUpperBound) q.u.setConstant(o.control_upper(0));
      if (a > first && with_nu)
        out.nu[a] = q.lambda.cols() ? Eigen::VectorXd(-q.lambda.col(0)) : Eigen::VectorXd::Zero(q.x.rows());
      out.phases.push_back(std::move(q));
    }
  }
  return out;
}

OcpTrajectory MultiArcProblem::merge(const OcpTrajectory& ex) const {
  OcpTrajectory out;
  const int N = original_.num_phases();
  out.event_times.resize(N + 1);
  for (int e = 0; e <= N; ++e) {
    out.event_times(e) = ex.event_times(event_map_[e]);
    if (static_cast<int>(ex.multipliers.size()) == expanded_.num_events())
      out.multipliers.push_back(ex.multipliers[event_map_[e]]);
    if (static_cast<int>(ex.nu.size()) == expanded_.num_events()) out.nu.push_back(ex.nu[event_map_[e]]);
  }
  out.parameters = ex.parameters;
  out.max_abs_hamiltonian = ex.max_abs_hamiltonian;
  out.min_hamiltonian_curvature = ex.min_hamiltonian_curvature;
  out.ok = ex.ok;
  out.error = ex.error;
  for (int k = 0; k < N; ++k) {
    const int first = first_arc_[k], last = k + 1 < N ? first_arc_[k + 1] : num_arcs();
    Eigen::Index total = 0;
    for (int a = first; a < last; ++a) total += ex.phases[a].t.size();
    PhaseTrajectory p;
    const PhaseTrajectory& f = ex.phases[first];
    p.t.resize(total);
    p.x.resize(f.x.rows(), total);
    p.lambda.resize(f.lambda.rows(), f.lambda.cols() ? total : 0);
    p.u.resize(f.u.rows(), total);
    p.H.resize(f.H.size() ? total : 0);
    p.Huu_min.resize(f.Huu_min.size() ? total : 0);
    p.g.resize(f.g.rows(), f.g.cols() ? total : 0);
    Eigen::Index c = 0;
    for (int a = first; a < last; ++a) {
      const PhaseTrajectory& q = ex.phases[a];
      const Eigen::Index M = q.t.size();
      p.t.segment(c, M) = q.t;
      p.x.middleCols(c, M) = q.x;
      if (p.lambda.cols()) p.lambda.middleCols(c, M) = q.lambda;
      p.u.middleCols(c, M) = q.u;
      if (p.H.size()) p.H.segment(c, M) = q.H;
      if (p.Huu_min.size()) p.Huu_min.segment(c, M) = q.Huu_min;
      if (p.g.cols()) p.g.middleCols(c, M) = q.g;
      c += M;
    }
    out.phases.push_back(std::move(p));
  }
  return out;
}

std::vector<Arc> MultiArcProblem::arcs(const OcpTrajectory& ex) const {
  std::vector<Arc> out;
  for (int a = 0; a < num_arcs(); ++a) {
    if (arcs_[a].control < 0) continue;
    out.push_back({arcs_[a].phase, arcs_[a].control, arcs_[a].kind, ex.event_times(a), ex.event_times(a + 1)});
  }
  return out;
}

std::string MultiArcProblem::describe(const OcpTrajectory& ex) const {
  std::string s;
  int phase = -1;
  for (const Arc& a : arcs(ex)) {
    if (a.phase != phase) {
      s += (s.empty() ? "" : "; ") + std::string("phase ") + std::to_string(a.phase) + ": ";
      phase = a.phase;
    } else {
      s += " - ";
    }
    s += arc_label(a.kind) + " [" + fmt(a.t_begin) + ", " + fmt(a.t_end) + "]";
  }
  return s;
}

ArcConditions MultiArcProblem::check(const OcpTrajectory& ex) const {
  ArcConditions r;
  if (static_cast<int>(ex.phases.size()) != num_arcs()) {
    r.ok = false;
    r.error = "the trajectory has " + std::to_string(ex.phases.size()) + " phases, the expanded problem " +
              std::to_string(num_arcs());
    return r;
  }
  const double T = original_.time_scale(), J = original_.cost_scale();
  for (int a = 0; a < num_arcs(); ++a) {
    const ArcInfo& info = arcs_[a];
    if (info.control < 0 || info.kind == ArcKind::kInterior) continue;
    const PhaseTrajectory& p = ex.phases[a];
    const PhaseModel& model = expanded_.phase(a);
    const SwitchingModel* sw = dynamic_cast<const SwitchingModel*>(&model);
    const Eigen::VectorXd& par = ex.parameters.size() == original_.num_parameters() ? ex.parameters
                                                                                    : original_.parameters();
    const PhaseOptions& o = original_.phase_options(info.phase);
    const std::string where_arc = expanded_.phase_options(a).name;
    for (Eigen::Index j = 0; j < p.t.size(); ++j) {
      // S = L_u + λᵀ f_u (physical), scaled S̃ = (T/J) S.
      PhaseEvaluation e;
      model.evaluate(p.t(j), p.x.col(j), p.u.col(j), par, DerivativeOrder::kFirst, PhaseVariables::kControls,
                     nullptr, &e);
      const double S = T / J * (e.dL(info.control) + p.lambda.col(j).dot(e.df.col(info.control)));
      const std::string at = where_arc + " at t = " + fmt(p.t(j)) + " s";
      if (!std::isfinite(S)) {
        r.ok = false;
        r.error = "switching function not finite at " + at;
        return r;
      }
      if (is_bang(info.kind)) {
        const double wrong = info.kind == ArcKind::kLowerBound ? -S : S;
        if (wrong > r.bang_sign) {
          r.bang_sign = wrong;
          r.bang_where = at;
        }
        continue;
      }
      r.has_singular = true;
      if (std::abs(S) >= r.singular_residual) {
        r.singular_residual = std::abs(S);
        r.singular_where = at;
      }
      // Kelley: −∂S̈/∂u ≥ 0, S̈ affine in u (scaled: T³/J).
      SwitchingValues lo, hi;
      std::string error;
      const double ul = o.control_lower(0), uh = o.control_upper(0);
      const Eigen::VectorXd ulo = Eigen::VectorXd::Constant(1, ul), uhi = Eigen::VectorXd::Constant(1, uh);
      if (!sw ||
          !sw->switching(info.control, ul, uh, p.t(j), p.x.col(j), p.lambda.col(j), ulo, par, &lo, &error) ||
          !sw->switching(info.control, ul, uh, p.t(j), p.x.col(j), p.lambda.col(j), uhi, par, &hi, &error)) {
        r.ok = false;
        r.error = "Kelley condition not evaluated at " + at + (error.empty() ? "" : ": " + error);
        return r;
      }
      const double kelley = -T * T * T / J * (hi.S2 - lo.S2) / (uh - ul);
      if (kelley < r.kelley) {
        r.kelley = kelley;
        r.kelley_where = at;
      }
    }
  }
  return r;
}

}  // namespace libopt
