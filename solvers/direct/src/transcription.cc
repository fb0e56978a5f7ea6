#include "transcription.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include <Eigen/Dense>

namespace libopt::direct_internal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ipopt's convention for "no bound".
double finite_or_big(double v) {
  if (v == kInf) return 2e19;
  if (v == -kInf) return -2e19;
  return v;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double clamp_into(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// Middle of [lo, hi] when both are finite, else `preferred` clamped into it.
double middle(double lo, double hi, double preferred) {
  if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
  return clamp_into(preferred, lo, hi);
}

}  // namespace

double unwrap_near(double angle, double reference) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return angle - kTwoPi * std::round((angle - reference) / kTwoPi);
}

Transcription::Transcription(const OcpProblem& problem, std::vector<Eigen::VectorXd> node_tau,
                             PathMask node_only)
    : problem_(&problem), node_only_(std::move(node_only)) {
  const int N = problem.num_phases();
  if (static_cast<int>(node_tau.size()) != N)
    throw std::invalid_argument("transcription: one mesh per phase expected");
  if (!node_only_.empty() && static_cast<int>(node_only_.size()) != N)
    throw std::invalid_argument("transcription: one node-only mask per phase expected");
  const double T = problem.time_scale();
  // Variables: per phase the points' z = (x̃, u), then the free event times.
  int nv = 0;
  for (int k = 0; k < N; ++k) {
    Phase ph{ScaledPhase(problem, k)};
    ph.tau_nodes = std::move(node_tau[k]);
    const int M = static_cast<int>(ph.tau_nodes.size());
    if (M < 2) throw std::invalid_argument("transcription: a phase needs at least two nodes");
    ph.tau_points.resize(2 * M - 1);
    for (int j = 0; j < M; ++j) {
      ph.tau_points(2 * j) = ph.tau_nodes(j);
      if (j + 1 < M) ph.tau_points(2 * j + 1) = 0.5 * (ph.tau_nodes(j) + ph.tau_nodes(j + 1));
    }
    ph.n = problem.num_states(k);
    ph.m = problem.num_controls(k);
    ph.ng = problem.phase(k).num_path_constraints();
    ph.nz = ph.n + ph.m;
    ph.offset = nv;
    nv += (2 * M - 1) * ph.nz;
    const PhaseOptions& opt = problem.phase_options(k);
    const Eigen::VectorXd D = problem.state_scale(k);
    ph.lower = Eigen::VectorXd::Constant(ph.nz, -kInf);
    ph.upper = Eigen::VectorXd::Constant(ph.nz, kInf);
    if (opt.state_lower.size()) ph.lower.head(ph.n) = opt.state_lower.cwiseQuotient(D);
    if (opt.state_upper.size()) ph.upper.head(ph.n) = opt.state_upper.cwiseQuotient(D);
    if (opt.control_lower.size()) ph.lower.tail(ph.m) = opt.control_lower;
    if (opt.control_upper.size()) ph.upper.tail(ph.m) = opt.control_upper;
    ph.groups = opt.unit_vector_controls;
    phases_.push_back(std::move(ph));
  }
  time_var_.assign(N + 1, -1);
  for (int e = 0; e <= N; ++e) {
    events_.emplace_back(problem, e);
    if (problem.event_time(e).free) time_var_[e] = nv++;
  }
  // Then the free parameters: every point and event depends on them.
  free_ = problem.free_parameters();
  param_scale_.resize(static_cast<Eigen::Index>(free_.size()));
  for (size_t j = 0; j < free_.size(); ++j) {
    param_var_.push_back(nv++);
    param_scale_(static_cast<Eigen::Index>(j)) = problem.parameter(free_[j]).scale;
  }
  for (int k = 0; k < N; ++k) {
    phases_[k].t0 = time_var_[k];
    phases_[k].t1 = time_var_[k + 1];
  }
  nvar_ = nv;
  (void)T;

  // Constraints and the Jacobian pattern (dense local blocks, row-major).
  int row = 0;
  auto add_block = [&](int row0, int rows, const std::vector<int>& cols) {
    for (int r = 0; r < rows; ++r)
      for (int c : cols) {
        jac_row_.push_back(row0 + r);
        jac_col_.push_back(c);
      }
  };
  for (int k = 0; k < N; ++k) {
    Phase& ph = phases_[k];
    const int M = num_nodes(k);
    ph.defect_row = row;
    ph.jac_defect = jacobian_nonzeros();
    for (int j = 0; j + 1 < M; ++j) {
      std::vector<int> cols;
      for (int p = 2 * j; p <= 2 * j + 2; ++p)
        for (int c = 0; c < ph.nz; ++c) cols.push_back(state_index(k, p) + c);
      if (ph.t0 >= 0) cols.push_back(ph.t0);
      if (ph.t1 >= 0) cols.push_back(ph.t1);
      for (int v : param_var_) cols.push_back(v);
      add_block(row, 2 * ph.n, cols);
      row += 2 * ph.n;
    }
    ph.path_row = row;
    ph.jac_path = jacobian_nonzeros();
    if (ph.ng > 0) {
      for (int i = 0; i < num_points(k); ++i) {
        add_block(row, ph.ng, point_locals(k, i));
        row += ph.ng;
      }
    }
    // |u_g|² − 1 = 0 at every point (nodes and midpoints: the controls of both).
    ph.unit_row = row;
    ph.jac_unit = jacobian_nonzeros();
    for (int i = 0; i < num_points(k); ++i)
      for (const std::vector<int>& g : ph.groups) {
        for (int c : g) {
          jac_row_.push_back(row);
          jac_col_.push_back(control_index(k, i) + c);
        }
        ++row;
      }
    ph.jac_order = jacobian_nonzeros();
    if (ph.t0 >= 0 || ph.t1 >= 0) {
      ph.order_row = row;
      std::vector<int> cols;
      if (ph.t0 >= 0) cols.push_back(ph.t0);
      if (ph.t1 >= 0) cols.push_back(ph.t1);
      add_block(row, 1, cols);
      row += 1;
    }
  }
  event_row_.assign(N + 1, 0);
  jac_event_.assign(N + 1, 0);
  for (int e = 0; e <= N; ++e) {
    event_row_[e] = row;
    jac_event_[e] = jacobian_nonzeros();
    add_block(row, events_[e].num_constraints(), event_locals(e));
    row += events_[e].num_constraints();
  }
  ncon_ = row;

  // Hessian pattern: the union of the local blocks' lower triangles.
  std::map<std::pair<int, int>, int> index;
  auto entry = [&](int a, int b) {
    const std::pair<int, int> key(std::max(a, b), std::min(a, b));
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(hess_row_.size());
    hess_row_.push_back(key.first);
    hess_col_.push_back(key.second);
    index.emplace(key, id);
    return id;
  };
  for (int k = 0; k < N; ++k) {
    Phase& ph = phases_[k];
    ph.hess_point.resize(num_points(k));
    for (int i = 0; i < num_points(k); ++i) {
      const std::vector<int> loc = point_locals(k, i);
      for (size_t a = 0; a < loc.size(); ++a)
        for (size_t b = 0; b <= a; ++b) ph.hess_point[i].push_back(entry(loc[a], loc[b]));
    }
  }
  hess_event_.resize(N + 1);
  event_locals_.resize(N + 1);
  for (int e = 0; e <= N; ++e) {
    event_locals_[e] = event_locals(e);
    const std::vector<int>& loc = event_locals_[e];
    for (size_t a = 0; a < loc.size(); ++a)
      for (size_t b = 0; b <= a; ++b) hess_event_[e].push_back(entry(loc[a], loc[b]));
  }
  first_point_.assign(N + 1, 0);
  first_interval_.assign(N + 1, 0);
  for (int k = 0; k < N; ++k) {
    first_point_[k + 1] = first_point_[k] + num_points(k);
    first_interval_[k + 1] = first_interval_[k] + num_nodes(k) - 1;
  }
}

template <class F>
void Transcription::for_each_point(TaskPool* pool, const Eigen::VectorXd& p, F&& f) const {
  for_each_item(pool, first_point_, &p, std::forward<F>(f));
}

template <class F>
void Transcription::for_each_interval(TaskPool* pool, F&& f) const {
  for_each_item(pool, first_interval_, nullptr, std::forward<F>(f));
}

template <class F>
void Transcription::for_each_item(TaskPool* pool, const std::vector<int>& first, const Eigen::VectorXd* p,
                                  F&& f) const {
  const int total = first.back();
  // Chunks of consecutive points: a few per thread, so that an uneven
  // chunk (e.g. a phase with costlier points) does not leave a thread idle,
  // and not so small that claiming them costs more than evaluating.
  constexpr int kMinChunk = 16;
  const int threads = pool ? pool->threads() : 1;
  const int chunk = std::max(kMinChunk, (total + 4 * threads - 1) / (4 * threads));
  const int chunks = (total + chunk - 1) / chunk;
  auto run = [&](int worker, int c) {
    std::optional<ParameterOverride> guard;  // a worker thread has none of its own
    if (p) guard.emplace(p);
    const int begin = c * chunk, end = std::min(total, begin + chunk);
    int k = static_cast<int>(std::upper_bound(first.begin(), first.end(), begin) - first.begin()) - 1;
    for (int g = begin; g < end; ++g) {
      while (g >= first[k + 1]) ++k;
      f(worker, k, g - first[k]);
    }
  };
  if (!pool || chunks == 1) {
    for (int c = 0; c < chunks; ++c) run(0, c);
  } else {
    pool->run(chunks, run);
  }
}

std::vector<int> Transcription::point_locals(int k, int i) const {
  const Phase& ph = phases_[k];
  std::vector<int> loc;
  for (int c = 0; c < ph.nz; ++c) loc.push_back(state_index(k, i) + c);
  if (ph.t0 >= 0) loc.push_back(ph.t0);
  if (ph.t1 >= 0) loc.push_back(ph.t1);
  for (int v : param_var_) loc.push_back(v);
  return loc;
}

std::vector<int> Transcription::event_locals(int e) const {
  std::vector<int> loc;
  if (time_var_[e] >= 0) loc.push_back(time_var_[e]);
  if (e > 0) {
    const int last = num_points(e - 1) - 1;
    for (int c = 0; c < phases_[e - 1].n; ++c) loc.push_back(state_index(e - 1, last) + c);
  }
  if (e < num_phases()) {
    for (int c = 0; c < phases_[e].n; ++c) loc.push_back(state_index(e, 0) + c);
  }
  for (int v : param_var_) loc.push_back(v);
  return loc;
}

Eigen::VectorXd Transcription::parameters(const double* x) const {
  Eigen::VectorXd p;
  parameters(x, &p);
  return p;
}

void Transcription::parameters(const double* x, Eigen::VectorXd* p) const {
  *p = problem_->parameters();  // into p's storage (no allocation once sized)
  for (size_t j = 0; j < free_.size(); ++j) (*p)(free_[j]) = param_scale_(static_cast<Eigen::Index>(j)) * x[param_var_[j]];
}

double Transcription::scaled_event_time(const double* x, int e) const {
  return time_var_[e] >= 0 ? x[time_var_[e]]
                           : problem_->event_time(e).value / problem_->time_scale();
}

void Transcription::phase_times(int k, const double* x, double* ta, double* tb) const {
  *ta = scaled_event_time(x, k);
  *tb = scaled_event_time(x, k + 1);
}

void Transcription::event_states(int e, const double* x, Eigen::VectorXd* xm,
                                 Eigen::VectorXd* xp) const {
  if (e == 0) xm->resize(0);
  if (e == num_phases()) xp->resize(0);
  if (e > 0) {
    const int n = phases_[e - 1].n;
    *xm = Eigen::Map<const Eigen::VectorXd>(x + state_index(e - 1, num_points(e - 1) - 1), n);
  }
  if (e < num_phases()) {
    *xp = Eigen::Map<const Eigen::VectorXd>(x + state_index(e, 0), phases_[e].n);
  }
}

std::string Transcription::constraint_name(int row) const {
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    const std::string where = "phase " + std::to_string(k);
    if (row >= ph.defect_row && row < ph.path_row) {
      const int j = (row - ph.defect_row) / (2 * ph.n), r = (row - ph.defect_row) % (2 * ph.n);
      return where + " interval " + std::to_string(j) + (r < ph.n ? " Simpson" : " Hermite") +
             " defect of " + problem_->state_name(k, r % ph.n);
    }
    if (ph.ng > 0 && row >= ph.path_row && row < ph.path_row + num_points(k) * ph.ng) {
      return where + " point " + std::to_string((row - ph.path_row) / ph.ng) +
             " path constraint " + std::to_string((row - ph.path_row) % ph.ng);
    }
    const int G = static_cast<int>(ph.groups.size());
    if (G > 0 && row >= ph.unit_row && row < ph.unit_row + num_points(k) * G)
      return where + " point " + std::to_string((row - ph.unit_row) / G) + " unit vector " +
             std::to_string((row - ph.unit_row) % G) + " (|u_g|^2 - 1)";
    if (row == ph.order_row) return where + " duration >= 0";
  }
  for (int e = 0; e <= num_phases(); ++e) {
    if (row >= event_row_[e] && row < event_row_[e] + events_[e].num_constraints())
      return problem_->event_name(e) + " constraint " + std::to_string(row - event_row_[e]);
  }
  return "constraint " + std::to_string(row);
}

void Transcription::bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    for (int i = 0; i < num_points(k); ++i)
      for (int c = 0; c < ph.nz; ++c) {
        x_l[state_index(k, i) + c] = finite_or_big(ph.lower(c));
        x_u[state_index(k, i) + c] = finite_or_big(ph.upper(c));
      }
  }
  const double T = problem_->time_scale();
  for (int e = 0; e <= num_phases(); ++e) {
    if (time_var_[e] < 0) continue;
    x_l[time_var_[e]] = finite_or_big(problem_->event_time(e).lower / T);
    x_u[time_var_[e]] = finite_or_big(problem_->event_time(e).upper / T);
  }
  for (size_t j = 0; j < free_.size(); ++j) {
    const ParameterSpec& spec = problem_->parameter(free_[j]);
    x_l[param_var_[j]] = finite_or_big(spec.lower / spec.scale);
    x_u[param_var_[j]] = finite_or_big(spec.upper / spec.scale);
  }
  for (int i = 0; i < ncon_; ++i) g_l[i] = g_u[i] = 0.0;
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    for (int r = 0; r < num_points(k) * ph.ng; ++r) g_l[ph.path_row + r] = -2e19;
    // Node-only constraints: the midpoint rows stay in the layout (the
    // multipliers keep their meaning on every mesh) but bind nothing.
    for (int i = 1; i < num_points(k); i += 2)
      for (int c = 0; c < ph.ng; ++c)
        if (node_only(k, c)) g_u[path_row(k, i) + c] = 2e19;
    if (ph.order_row >= 0) g_u[ph.order_row] = 2e19;
  }
}

bool Transcription::node_only(int k, int c) const {
  return !node_only_.empty() && c < static_cast<int>(node_only_[k].size()) && node_only_[k][c];
}

PathMask Transcription::state_only_path_constraints(const double* x) const {
  Workspace ws;
  PathMask out(num_phases());
  const bool finite = evaluate_first(x, &ws);
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    out[k].assign(ph.ng, finite && ph.m > 0);
    if (!finite) continue;
    for (int i = 0; i < num_points(k); ++i)
      for (int c = 0; c < ph.ng; ++c)
        if (ws.points[k][i].dg.block(c, ph.n, 1, ph.m).cwiseAbs().maxCoeff() != 0.0) out[k][c] = false;
  }
  return out;
}

std::vector<std::vector<bool>> Transcription::junction_intervals(const double* x,
                                                                 double active_tolerance) const {
  Workspace ws;
  std::vector<std::vector<bool>> out(num_phases());
  const bool finite = evaluate_first(x, &ws);
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    const int M = num_nodes(k);
    out[k].assign(M - 1, false);
    if (!finite || ph.ng == 0) continue;
    std::vector<bool> junction(M - 1, false);
    for (int c = 0; c < ph.ng; ++c) {
      // Activity at a node; a midpoint where it is enforced counts with the
      // interval's nodes (an arc may start or end inside an interval).
      auto active = [&](int i) { return ws.points[k][i].g(c) >= -active_tolerance; };
      for (int j = 0; j + 1 < M; ++j) {
        bool any = active(2 * j) || active(2 * j + 2), all = active(2 * j) && active(2 * j + 2);
        if (!node_only(k, c)) {
          any = any || active(2 * j + 1);
          all = all && active(2 * j + 1);
        }
        if (any && !all) junction[j] = true;
      }
    }
    for (int j = 0; j + 1 < M; ++j)
      if (junction[j])
        for (int d = -1; d <= 1; ++d)
          if (j + d >= 0 && j + d + 1 < M) out[k][j + d] = true;
  }
  return out;
}

bool Transcription::evaluate_first(const double* x, Workspace* ws) const {
  if (ws->valid) return ws->finite;
  const int N = num_phases();
  ws->points.resize(N);
  ws->events.resize(N + 1);
  ws->x_minus.resize(N + 1);
  ws->x_plus.resize(N + 1);
  Eigen::VectorXd& p = ws->parameters;
  parameters(x, &p);
  const ParameterOverride guard(&p);
  std::vector<double>&ta = ws->ta, &tb = ws->tb;
  ta.resize(N);
  tb.resize(N);
  for (int k = 0; k < N; ++k) {
    phase_times(k, x, &ta[k], &tb[k]);
    ws->points[k].resize(num_points(k));
  }
  const auto t0 = std::chrono::steady_clock::now();
  TaskPool* pool = ws->pool ? ws->pool->use() : nullptr;
  for_each_point(pool, p, [&](int, int k, int i) {
    const Phase& ph = phases_[k];
    const double t = ta[k] + ph.tau_points(i) * (tb[k] - ta[k]);
    Eigen::Map<const Eigen::VectorXd> xs(x + state_index(k, i), ph.n);
    Eigen::Map<const Eigen::VectorXd> u(x + control_index(k, i), ph.m);
    ph.sp.evaluate(t, xs, u, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &ws->points[k][i]);
  });
  if (ws->pool) ws->pool->observe(seconds_since(t0));
  bool finite = true;
  for (int k = 0; k < N && finite; ++k)
    for (int i = 0; i < num_points(k) && finite; ++i) {
      const PhaseEvaluation& ev = ws->points[k][i];
      finite = ev.finite;
      if (!finite) {
        const double t = ta[k] + phases_[k].tau_points(i) * (tb[k] - ta[k]);
        ws->non_finite = describe_non_finite(k, i, problem_->time_scale() * t, ev);
      }
    }
  for (int e = 0; e <= N && finite; ++e) {
    event_states(e, x, &ws->x_minus[e], &ws->x_plus[e]);
    events_[e].evaluate(scaled_event_time(x, e), ws->x_minus[e], ws->x_plus[e], DerivativeOrder::kFirst,
                        1.0, nullptr, &ws->events[e]);
    finite = ws->events[e].finite;
    if (!finite) {
      const EventEvaluation& ee = ws->events[e];
      ws->non_finite = "event " + std::to_string(e) + " (" + problem_->event_name(e) + "): " +
                       (!ee.psi.allFinite() ? "constraints" : std::isfinite(ee.phi) ? "derivatives" : "cost") +
                       " not finite";
    }
  }
  if (finite) ws->non_finite.clear();
  ws->valid = true;
  ws->finite = finite;
  return finite;
}

std::string Transcription::describe_non_finite(int k, int i, double t, const PhaseEvaluation& ev) const {
  const char* what = !ev.f.allFinite()                       ? "dynamics"
                     : !std::isfinite(ev.L)                  ? "running cost"
                     : !ev.g.allFinite()                     ? "path constraints"
                     : !ev.df.allFinite()                    ? "derivatives of the dynamics"
                     : !ev.dL.allFinite()                    ? "derivatives of the running cost"
                                                             : "derivatives of the path constraints";
  const std::string& name = problem_->phase_options(k).name;
  char where[160];
  std::snprintf(where, sizeof where, "point %d (%s, tau = %.6g, t = %.6g s)", i, i % 2 == 0 ? "node" : "midpoint",
                phases_[k].tau_points(i), t);
  return "phase " + std::to_string(k) + (name.empty() ? "" : " (" + name + ")") + " " + where + ": " + what +
         " not finite";
}

bool Transcription::objective(const double* x, Workspace* ws, double* f) const {
  if (!evaluate_first(x, ws)) return false;
  double J = 0.0;
  for (int e = 0; e <= num_phases(); ++e) J += ws->events[e].phi;
  for (int k = 0; k < num_phases(); ++k) {
    if (!phases_[k].sp.model().has_running_cost()) continue;
    double ta, tb;
    phase_times(k, x, &ta, &tb);
    const Eigen::VectorXd& tn = phases_[k].tau_nodes;
    for (int j = 0; j + 1 < num_nodes(k); ++j) {
      const double w = (tn(j + 1) - tn(j)) * (tb - ta) / 6.0;
      J += w * (ws->points[k][2 * j].L + 4.0 * ws->points[k][2 * j + 1].L +
                ws->points[k][2 * j + 2].L);
    }
  }
  *f = J;
  return std::isfinite(J);
}

bool Transcription::objective_gradient(const double* x, Workspace* ws, double* grad) const {
  if (!evaluate_first(x, ws)) return false;
  std::fill(grad, grad + nvar_, 0.0);
  for (int e = 0; e <= num_phases(); ++e) {
    const std::vector<int>& loc = event_locals_[e];
    const Eigen::RowVectorXd& d = ws->events[e].dphi;
    int c = 0;
    if (time_var_[e] >= 0) grad[loc[c++]] += d(0);
    const int nm = e > 0 ? phases_[e - 1].n : 0, np = e < num_phases() ? phases_[e].n : 0;
    for (int i = 0; i < nm + np; ++i) grad[loc[c++]] += d(1 + i);
    for (size_t j = 0; j < free_.size(); ++j) grad[param_var_[j]] += d(1 + nm + np + free_[j]);
  }
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    if (!ph.sp.model().has_running_cost()) continue;
    double ta, tb;
    phase_times(k, x, &ta, &tb);
    const double h = tb - ta;
    for (int i = 0; i < num_points(k); ++i) {
      const double q = point_weight(k, i);
      const PhaseEvaluation& ev = ws->points[k][i];
      const double tau = ph.tau_points(i), Lt = ev.dL(ph.nz);
      for (int c = 0; c < ph.nz; ++c) grad[state_index(k, i) + c] += h * q * ev.dL(c);
      if (ph.t0 >= 0) grad[ph.t0] += q * (-ev.L + h * (1.0 - tau) * Lt);
      if (ph.t1 >= 0) grad[ph.t1] += q * (ev.L + h * tau * Lt);
      for (size_t j = 0; j < free_.size(); ++j)
        grad[param_var_[j]] += h * q * ev.dL(ph.nz + 1 + free_[j]);
    }
  }
  return true;
}

bool Transcription::constraints(const double* x, Workspace* ws, double* g) const {
  if (!evaluate_first(x, ws)) return false;
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    double ta, tb;
    phase_times(k, x, &ta, &tb);
    const double h = tb - ta;
    const int n = ph.n;
    for (int j = 0; j + 1 < num_nodes(k); ++j) {
      const double dt = (ph.tau_nodes(j + 1) - ph.tau_nodes(j)) * h;
      Eigen::Map<const Eigen::VectorXd> x0(x + state_index(k, 2 * j), n),
          xm(x + state_index(k, 2 * j + 1), n), x1(x + state_index(k, 2 * j + 2), n);
      const Eigen::VectorXd& f0 = ws->points[k][2 * j].f;
      const Eigen::VectorXd& fm = ws->points[k][2 * j + 1].f;
      const Eigen::VectorXd& f1 = ws->points[k][2 * j + 2].f;
      Eigen::Map<Eigen::VectorXd>(g + simpson_row(k, j), n) =
          x1 - x0 - dt / 6.0 * (f0 + 4.0 * fm + f1);
      Eigen::Map<Eigen::VectorXd>(g + hermite_row(k, j), n) =
          xm - 0.5 * (x0 + x1) - dt / 8.0 * (f0 - f1);
    }
    for (int i = 0; i < num_points(k) && ph.ng > 0; ++i)
      Eigen::Map<Eigen::VectorXd>(g + path_row(k, i), ph.ng) = ws->points[k][i].g;
    for (int i = 0; i < num_points(k); ++i)
      for (size_t a = 0; a < ph.groups.size(); ++a) {
        double s = -1.0;
        for (int c : ph.groups[a]) s += x[control_index(k, i) + c] * x[control_index(k, i) + c];
        g[unit_row(k, i) + static_cast<int>(a)] = s;
      }
    if (ph.order_row >= 0) g[ph.order_row] = h;
  }
  for (int e = 0; e <= num_phases(); ++e) {
    const int nc = events_[e].num_constraints();
    Eigen::Map<Eigen::VectorXd>(g + event_row_[e], nc) = ws->events[e].psi;
  }
  return true;
}

void Transcription::jacobian_structure(int* rows, int* cols) const {
  std::copy(jac_row_.begin(), jac_row_.end(), rows);
  std::copy(jac_col_.begin(), jac_col_.end(), cols);
}

bool Transcription::jacobian_values(const double* x, Workspace* ws, double* values) const {
  if (!evaluate_first(x, ws)) return false;
  const int nq = num_free_parameters();
  TaskPool* pool = ws->pool ? ws->pool->use() : nullptr;
  std::vector<double>& hs = ws->durations;
  hs.resize(num_phases());
  for (int k = 0; k < num_phases(); ++k) {
    double ta, tb;
    phase_times(k, x, &ta, &tb);
    hs[k] = tb - ta;
  }
  // The defect rows of each interval: a dense block over the interval's
  // three points, the phase's free end times and the free parameters,
  // assembled in place (its nonzeros are stored row by row).
  for_each_interval(pool, [&](int, int k, int j) {
    const Phase& ph = phases_[k];
    const double h = hs[k];
    const int n = ph.n, nz = ph.nz;
    const int nt = (ph.t0 >= 0) + (ph.t1 >= 0);
    const int L = 3 * nz + nt + nq;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> block(
        values + ph.jac_defect + j * 2 * n * L, 2 * n, L);
    block.setZero();
    const double dtau = ph.tau_nodes(j + 1) - ph.tau_nodes(j);
    // Linear parts.
    for (int r = 0; r < n; ++r) {
      block(r, r) = -1.0;               // Simpson: −x_j
      block(r, 2 * nz + r) = 1.0;       // +x_{j+1}
      block(n + r, r) = -0.5;           // Hermite: −x_j/2
      block(n + r, nz + r) = 1.0;       // +x_m
      block(n + r, 2 * nz + r) = -0.5;  // −x_{j+1}/2
    }
    // Terms −coef·h·F_p of the Simpson (rows 0..n) and Hermite (n..2n) defects.
    const double simpson[3] = {dtau / 6.0, 4.0 * dtau / 6.0, dtau / 6.0};
    const double hermite[3] = {dtau / 8.0, 0.0, -dtau / 8.0};
    for (int p = 0; p < 3; ++p) {
      const PhaseEvaluation& ev = ws->points[k][2 * j + p];
      const double tau = ph.tau_points(2 * j + p);
      const auto A = ev.df.leftCols(nz);
      const auto a = ev.df.col(nz);
      for (int part = 0; part < 2; ++part) {
        const double coef = part == 0 ? simpson[p] : hermite[p];
        if (coef == 0.0) continue;
        block.block(part * n, p * nz, n, nz) -= coef * h * A;
        int c = 3 * nz;
        if (ph.t0 >= 0) block.block(part * n, c++, n, 1) -= coef * (-ev.f + h * (1.0 - tau) * a);
        if (ph.t1 >= 0) block.block(part * n, c++, n, 1) -= coef * (ev.f + h * tau * a);
        for (int q = 0; q < nq; ++q)
          block.block(part * n, c++, n, 1) -= coef * h * ev.df.col(nz + 1 + free_[q]);
      }
    }
  });
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    const int nz = ph.nz;
    const int nt = (ph.t0 >= 0) + (ph.t1 >= 0);
    if (ph.ng > 0) {
      const int Lp = nz + nt + nq;
      for (int i = 0; i < num_points(k); ++i) {
        const PhaseEvaluation& ev = ws->points[k][i];
        const double tau = ph.tau_points(i);
        double* out = values + ph.jac_path + i * ph.ng * Lp;
        for (int r = 0; r < ph.ng; ++r) {
          int c = 0;
          for (; c < nz; ++c) out[r * Lp + c] = ev.dg(r, c);
          if (ph.t0 >= 0) out[r * Lp + c++] = (1.0 - tau) * ev.dg(r, nz);
          if (ph.t1 >= 0) out[r * Lp + c++] = tau * ev.dg(r, nz);
          for (int q = 0; q < nq; ++q) out[r * Lp + c++] = ev.dg(r, nz + 1 + free_[q]);
        }
      }
    }
    {
      int id = ph.jac_unit;
      for (int i = 0; i < num_points(k); ++i)
        for (const std::vector<int>& g : ph.groups)
          for (int c : g) values[id++] = 2.0 * x[control_index(k, i) + c];
    }
    if (ph.order_row >= 0) {
      int c = ph.jac_order;
      if (ph.t0 >= 0) values[c++] = -1.0;
      if (ph.t1 >= 0) values[c++] = 1.0;
    }
  }
  for (int e = 0; e <= num_phases(); ++e) {
    const Eigen::MatrixXd& d = ws->events[e].dpsi;
    const int nc = events_[e].num_constraints();
    const int nm = e > 0 ? phases_[e - 1].n : 0, np = e < num_phases() ? phases_[e].n : 0;
    const bool free = time_var_[e] >= 0;
    const int L = free + nm + np + nq;
    double* out = values + jac_event_[e];
    for (int r = 0; r < nc; ++r) {
      int c = 0;
      if (free) out[r * L + c++] = d(r, 0);
      for (int i = 0; i < nm + np; ++i) out[r * L + c++] = d(r, 1 + i);
      for (int q = 0; q < nq; ++q) out[r * L + c++] = d(r, 1 + nm + np + free_[q]);
    }
  }
  return true;
}

void Transcription::hessian_structure(int* rows, int* cols) const {
  std::copy(hess_row_.begin(), hess_row_.end(), rows);
  std::copy(hess_col_.begin(), hess_col_.end(), cols);
}

bool Transcription::point_hessian(int k, int i, const double* x, double obj_factor,
                                  const double* lambda, const Eigen::VectorXd& p,
                                  PointHessianScratch* sc, Eigen::MatrixXd* local) const {
  const Phase& ph = phases_[k];
  double ta, tb;
  phase_times(k, x, &ta, &tb);
  const double h = tb - ta;
  const int n = ph.n, nz = ph.nz, M = num_nodes(k);
  const int nq = num_free_parameters(), np_all = static_cast<int>(p.size());
  const Eigen::VectorXd& tn = ph.tau_nodes;
  PhaseEvaluation& ev = sc->point;
  PhaseWeights& w = sc->weights;
  Eigen::VectorXd& beta = sc->beta;
  // ℒ_i = h (ρ L̃ + βᵀ f̃) + γᵀ g at this point.
  double rho = 0.0;
  beta.setZero(n);
  auto mu = [&](int j) { return Eigen::Map<const Eigen::VectorXd>(lambda + simpson_row(k, j), n); };
  auto eta = [&](int j) { return Eigen::Map<const Eigen::VectorXd>(lambda + hermite_row(k, j), n); };
  if (i % 2 == 1) {
    const int j = i / 2;
    const double dtau = tn(j + 1) - tn(j);
    rho = obj_factor * 4.0 * dtau / 6.0;
    beta = -(4.0 * dtau / 6.0) * mu(j);
  } else {
    const int j = i / 2;
    if (j > 0) {  // right end of interval j − 1
      const double dtau = tn(j) - tn(j - 1);
      rho += obj_factor * dtau / 6.0;
      beta += -(dtau / 6.0) * mu(j - 1) + (dtau / 8.0) * eta(j - 1);
    }
    if (j + 1 < M) {  // left end of interval j
      const double dtau = tn(j + 1) - tn(j);
      rho += obj_factor * dtau / 6.0;
      beta += -(dtau / 6.0) * mu(j) - (dtau / 8.0) * eta(j);
    }
  }
  if (!ph.sp.model().has_running_cost()) rho = 0.0;
  w.running_cost = h * rho;
  w.dynamics = h * beta;
  if (ph.ng > 0)
    w.path_constraints = Eigen::Map<const Eigen::VectorXd>(lambda + path_row(k, i), ph.ng);
  else
    w.path_constraints.resize(0);
  const double tau = ph.tau_points(i);
  const double t = ta + tau * h;
  Eigen::Map<const Eigen::VectorXd> xs(x + state_index(k, i), n);
  Eigen::Map<const Eigen::VectorXd> u(x + control_index(k, i), ph.m);
  ph.sp.evaluate(t, xs, u, DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &ev);
  if (!ev.finite) return false;
  const int nt = (ph.t0 >= 0) + (ph.t1 >= 0);
  if (nt == 0 && nq == 0) {
    *local = ev.hessian.topLeftCorner(nz, nz);
    return true;
  }
  // Ψ(w, h) = h s(w) + G(w) with w = (z, t, p); its Hessian, then
  // mapped to the local variables (z, t̃_a, t̃_b, p̃_free) by
  // t = t̃_a + τ h, h = t̃_b − t̃_a, p_i = p̃_j (the columns are already
  // per scaled parameter). The map is linear: no second-order term.
  const int nw = nz + 1 + np_all;
  sc->s.noalias() = rho * ev.dL;
  sc->s.noalias() += beta.transpose() * ev.df;  // ∂s/∂(x, u, t, p)
  Eigen::MatrixXd& Psi = sc->Psi;
  Psi.setZero(nw + 1, nw + 1);
  Psi.topLeftCorner(nw, nw) = ev.hessian.topLeftCorner(nw, nw);
  Psi.block(nw, 0, 1, nw) = sc->s.head(nw);
  Psi.block(0, nw, nw, 1) = sc->s.head(nw).transpose();
  // The map E (column c: local variable c in terms of Ψ's rows) has at
  // most two entries per column: z_c: row z_c; t̃_a: (1 − τ) on row t and
  // −1 on row h; t̃_b: τ on row t and 1 on row h; p̃_q: row p_q.
  // local = Eᵀ Ψ E as sums over those entries: the same sums a dense
  // product forms (its other terms are exact zeros), without its cost.
  std::vector<MapColumn>& E = sc->map;
  E.clear();
  for (int a = 0; a < nz; ++a) E.push_back({a, 1.0, -1, 0.0});
  if (ph.t0 >= 0) E.push_back({nz, 1.0 - tau, nw, -1.0});
  if (ph.t1 >= 0) E.push_back({nz, tau, nw, 1.0});
  for (int q = 0; q < nq; ++q) E.push_back({nz + 1 + free_[q], 1.0, -1, 0.0});
  const int nl = static_cast<int>(E.size());
  Eigen::MatrixXd& PsiE = sc->PsiE;
  PsiE.resize(nw + 1, nl);
  for (int c = 0; c < nl; ++c) {
    PsiE.col(c) = Psi.col(E[c].row) * E[c].weight;
    if (E[c].row2 >= 0) PsiE.col(c) += Psi.col(E[c].row2) * E[c].weight2;
  }
  local->resize(nl, nl);
  for (int c = 0; c < nl; ++c) {
    local->row(c) = E[c].weight * PsiE.row(E[c].row);
    if (E[c].row2 >= 0) local->row(c) += E[c].weight2 * PsiE.row(E[c].row2);
  }
  return true;
}

bool Transcription::hessian_values(const double* x, double obj_factor, const double* lambda,
                                   double* values, HessianScratch* scratch) const {
  HessianScratch temporary;
  HessianScratch& sc = scratch ? *scratch : temporary;
  std::fill(values, values + hessian_nonzeros(), 0.0);
  auto scatter = [&](const std::vector<int>& ids, const auto& H) {
    int id = 0;
    for (Eigen::Index a = 0; a < H.rows(); ++a)
      for (Eigen::Index b = 0; b <= a; ++b) values[ids[id++]] += H(a, b);
  };
  Eigen::VectorXd& p = sc.parameters;
  parameters(x, &p);
  const ParameterOverride guard(&p);
  const int nq = num_free_parameters();
  // The points' blocks (in parallel when there is a pool), then summed in
  // point order here.
  TaskPool* pool = sc.pool ? sc.pool->use() : nullptr;
  sc.workers.resize(pool ? pool->threads() : 1);
  for (auto& phases : sc.workers) phases.resize(num_phases());
  sc.local.resize(num_phases());
  sc.finite.resize(num_phases());
  for (int k = 0; k < num_phases(); ++k) {
    sc.local[k].resize(num_points(k));
    sc.finite[k].resize(num_points(k));
  }
  const auto t0 = std::chrono::steady_clock::now();
  for_each_point(pool, p, [&](int worker, int k, int i) {
    sc.finite[k][i] = point_hessian(k, i, x, obj_factor, lambda, p, &sc.workers[worker][k], &sc.local[k][i]);
  });
  if (sc.pool) sc.pool->observe(seconds_since(t0));
  for (int k = 0; k < num_phases(); ++k)
    for (int i = 0; i < num_points(k); ++i) {
      if (!sc.finite[k][i]) return false;
      scatter(phases_[k].hess_point[i], sc.local[k][i]);
    }
  // The rows |u_g|² − 1 = 0: 2ν on the diagonal of the grouped controls
  // (local index n + c of the point's block, see point_locals).
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    for (int i = 0; i < num_points(k); ++i)
      for (size_t a = 0; a < ph.groups.size(); ++a) {
        const double nu = lambda[unit_row(k, i) + static_cast<int>(a)];
        for (int c : ph.groups[a]) {
          const int l = ph.n + c;
          values[ph.hess_point[i][l * (l + 1) / 2 + l]] += 2.0 * nu;
        }
      }
  }
  sc.events.resize(num_phases() + 1);
  sc.nu.resize(num_phases() + 1);
  sc.x_minus.resize(num_phases() + 1);
  sc.x_plus.resize(num_phases() + 1);
  for (int e = 0; e <= num_phases(); ++e) {
    EventEvaluation& ee = sc.events[e];
    event_states(e, x, &sc.x_minus[e], &sc.x_plus[e]);
    const int nc = events_[e].num_constraints();
    Eigen::VectorXd& nu = sc.nu[e];
    nu = Eigen::Map<const Eigen::VectorXd>(lambda + event_row_[e], nc);
    events_[e].evaluate(scaled_event_time(x, e), sc.x_minus[e], sc.x_plus[e], DerivativeOrder::kSecond,
                        obj_factor, &nu, &ee);
    if (!ee.finite) return false;
    const bool free = time_var_[e] >= 0;
    const int nx = static_cast<int>(sc.x_minus[e].size() + sc.x_plus[e].size());
    const int off = free ? 0 : 1;
    if (nq == 0) {
      scatter(hess_event_[e], ee.hessian.block(off, off, nx + free, nx + free));
      continue;
    }
    // The local variables (t̃ if free, x̃⁻, x̃⁺, p̃_free) among v = (t̃, x̃⁻, x̃⁺, p).
    std::vector<int>& pick = sc.pick;
    pick.clear();
    for (int a = off; a < 1 + nx; ++a) pick.push_back(a);
    for (int q = 0; q < nq; ++q) pick.push_back(1 + nx + free_[q]);
    const int nl = static_cast<int>(pick.size());
    sc.event_local.resize(nl, nl);
    for (int a = 0; a < nl; ++a)
      for (int b = 0; b < nl; ++b) sc.event_local(a, b) = ee.hessian(pick[a], pick[b]);
    scatter(hess_event_[e], sc.event_local);
  }
  return true;
}

void Transcription::interpolate(int k, const double* x, double tau, Eigen::VectorXd* xs,
                                Eigen::VectorXd* u, Eigen::VectorXd* dxs) const {
  const Phase& ph = phases_[k];
  const Eigen::VectorXd& tn = ph.tau_nodes;
  const int M = num_nodes(k);
  int j = static_cast<int>(std::upper_bound(tn.data(), tn.data() + M, tau) - tn.data()) - 1;
  j = std::min(std::max(j, 0), M - 2);
  const double dtau = tn(j + 1) - tn(j);
  const double s = (tau - tn(j)) / dtau;
  double ta, tb;
  phase_times(k, x, &ta, &tb);
  const double h = tb - ta;
  const int n = ph.n;
  Eigen::Map<const Eigen::VectorXd> x0(x + state_index(k, 2 * j), n),
      x1(x + state_index(k, 2 * j + 2), n);
  Eigen::Map<const Eigen::VectorXd> u0(x + control_index(k, 2 * j), ph.m),
      um(x + control_index(k, 2 * j + 1), ph.m), u1(x + control_index(k, 2 * j + 2), ph.m);
  PhaseEvaluation e0, e1;
  ph.sp.evaluate(ta + tn(j) * h, x0, u0, DerivativeOrder::kValue, PhaseVariables::kAll, nullptr,
                 &e0);
  ph.sp.evaluate(ta + tn(j + 1) * h, x1, u1, DerivativeOrder::kValue, PhaseVariables::kAll,
                 nullptr, &e1);
  // Cubic Hermite in s with slopes dx/ds = Δτ h f̃.
  const Eigen::VectorXd d0 = dtau * h * e0.f, d1 = dtau * h * e1.f;
  const double s2 = s * s, s3 = s2 * s;
  *xs = (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * x1 +
        (s3 - s2) * d1;
  if (dxs) {
    *dxs = ((6 * s2 - 6 * s) * x0 + (3 * s2 - 4 * s + 1) * d0 + (-6 * s2 + 6 * s) * x1 +
            (3 * s2 - 2 * s) * d1) /
           dtau;
  }
  // Quadratic through (0, u_j), (½, u_m), (1, u_{j+1}); angle controls
  // (period 2π, any branch at any point) unwrapped from u_j first.
  Eigen::VectorXd vm = um, v1 = u1;
  const std::vector<bool>& angle = problem_->phase_options(k).angle_controls;
  for (int c = 0; c < ph.m; ++c) {
    if (c < static_cast<int>(angle.size()) && angle[c]) {
      vm(c) = unwrap_near(vm(c), u0(c));
      v1(c) = unwrap_near(v1(c), vm(c));
    }
  }
  *u = 2.0 * (s - 0.5) * (s - 1.0) * u0 - 4.0 * s * (s - 1.0) * vm + 2.0 * s * (s - 0.5) * v1;
  normalize_groups(k, u->data());
}

void Transcription::normalize_groups(int k, double* u) const {
  for (const std::vector<int>& g : phases_[k].groups) {
    double norm = 0.0;
    for (int c : g) norm += u[c] * u[c];
    norm = std::sqrt(norm);
    // A zero vector has no direction: equal components (any unit vector
    // would do; this one favours no axis).
    for (int c : g) u[c] = norm > 0 ? u[c] / norm : 1.0 / std::sqrt(static_cast<double>(g.size()));
  }
}

std::vector<Eigen::VectorXd> Transcription::error_estimate(const double* x, double* max) const {
  std::vector<Eigen::VectorXd> out(num_phases());
  *max = 0.0;
  const Eigen::VectorXd p = parameters(x);
  const ParameterOverride guard(&p);
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    double ta, tb;
    phase_times(k, x, &ta, &tb);
    const double h = tb - ta;
    const Eigen::VectorXd& tn = ph.tau_nodes;
    out[k] = Eigen::VectorXd::Zero(num_nodes(k) - 1);
    for (int j = 0; j + 1 < num_nodes(k); ++j) {
      const double dtau = tn(j + 1) - tn(j);
      double worst = 0.0;
      for (double s : {0.25, 0.75}) {
        const double tau = tn(j) + s * dtau;
        Eigen::VectorXd xs, u, dxs;
        interpolate(k, x, tau, &xs, &u, &dxs);
        PhaseEvaluation ev;
        ph.sp.evaluate(ta + tau * h, xs, u, DerivativeOrder::kValue, PhaseVariables::kAll,
                       nullptr, &ev);
        const double d = (dxs - h * ev.f).lpNorm<Eigen::Infinity>() /
                         (1.0 + xs.lpNorm<Eigen::Infinity>());
        worst = std::max(worst, std::isfinite(d) ? d : kInf);
      }
      out[k](j) = dtau * worst;
      *max = std::max(*max, out[k](j));
    }
  }
  return out;
}

Eigen::VectorXd Transcription::initial_point(const std::vector<StateGuess>* guess) const {
  const int N = num_phases();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nvar_);
  const double T = problem_->time_scale();
  for (int e = 0; e <= N; ++e)
    if (time_var_[e] >= 0) z(time_var_[e]) = problem_->event_time(e).value / T;
  // Free parameters from the statement's values (a guess's values reach
  // the statement through OcpProblem::set_parameter_value), inside the bounds.
  for (size_t j = 0; j < free_.size(); ++j) {
    const ParameterSpec& spec = problem_->parameter(free_[j]);
    z(param_var_[j]) = clamp_into(spec.value, spec.lower, spec.upper) / spec.scale;
  }
  const Eigen::VectorXd p = parameters(z.data());
  const ParameterOverride guard(&p);
  if (guess && static_cast<int>(guess->size()) != N)
    throw std::invalid_argument("solve_direct: " + std::to_string(guess->size()) +
                                " state guesses for " + std::to_string(N) + " phases");
  // Automatic guess: boundary values that satisfy the event constraints in
  // the least-squares sense, by minimum-norm Gauss–Newton from the middle of
  // the bounds (or the previous phase's start).
  std::vector<Eigen::VectorXd> start(N), end(N);
  if (!guess) {
    for (int k = 0; k < N; ++k) {
      const Phase& ph = phases_[k];
      start[k].resize(ph.n);
      for (int c = 0; c < ph.n; ++c) start[k](c) = middle(ph.lower(c), ph.upper(c), 0.0);
      end[k] = start[k];
    }
    for (int e = 0; e <= N; ++e) {
      const int nm = e > 0 ? phases_[e - 1].n : 0, np = e < N ? phases_[e].n : 0;
      Eigen::VectorXd v(nm + np);
      if (e > 0) v.head(nm) = start[e - 1];
      if (e < N) v.tail(np) = (e > 0 && np == nm) ? start[e - 1] : start[e];
      const double t = z.size() && time_var_[e] >= 0 ? z(time_var_[e])
                                                      : problem_->event_time(e).value / T;
      EventEvaluation ee;
      for (int it = 0; it < 30; ++it) {
        events_[e].evaluate(t, v.head(nm), v.tail(np), DerivativeOrder::kFirst, 1.0, nullptr, &ee);
        if (!ee.finite || ee.psi.size() == 0 || ee.psi.lpNorm<Eigen::Infinity>() < 1e-13) break;
        const Eigen::MatrixXd Jx = ee.dpsi.middleCols(1, nm + np);
        const Eigen::VectorXd step = Jx.completeOrthogonalDecomposition().solve(ee.psi);
        if (!step.allFinite()) break;
        Eigen::VectorXd trial = v - step;
        events_[e].evaluate(t, trial.head(nm), trial.tail(np), DerivativeOrder::kValue, 1.0,
                            nullptr, &ee);
        if (!ee.finite) break;
        v = trial;
      }
      if (e > 0) end[e - 1] = v.head(nm);
      if (e < N) start[e] = v.tail(np);
    }
  }
  for (int k = 0; k < N; ++k) {
    const Phase& ph = phases_[k];
    Eigen::VectorXd D = problem_->state_scale(k);
    if (guess) {
      const StateGuess& g = (*guess)[k];
      if (g.x.rows() != ph.n || g.x.cols() != g.tau.size() || g.tau.size() < 2)
        throw std::invalid_argument("solve_direct: guess of phase " + std::to_string(k) +
                                    ": x must be " + std::to_string(ph.n) +
                                    " x tau.size() with at least two points");
      if (g.u.size() && (g.u.rows() != ph.m || g.u.cols() != g.tau.size()))
        throw std::invalid_argument("solve_direct: guess of phase " + std::to_string(k) +
                                    ": u must be " + std::to_string(ph.m) + " x tau.size()");
      for (Eigen::Index i = 1; i < g.tau.size(); ++i)
        if (!(g.tau(i) > g.tau(i - 1)))
          throw std::invalid_argument("solve_direct: guess of phase " + std::to_string(k) +
                                      ": tau must increase");
    }
    for (int i = 0; i < num_points(k); ++i) {
      const double tau = ph.tau_points(i);
      Eigen::VectorXd xs(ph.n);
      if (guess) {
        const StateGuess& g = (*guess)[k];
        const Eigen::Index M = g.tau.size();
        Eigen::Index j = std::upper_bound(g.tau.data(), g.tau.data() + M, tau) - g.tau.data() - 1;
        j = std::min<Eigen::Index>(std::max<Eigen::Index>(j, 0), M - 2);
        const double s = clamp_into((tau - g.tau(j)) / (g.tau(j + 1) - g.tau(j)), 0.0, 1.0);
        xs = ((1.0 - s) * g.x.col(j) + s * g.x.col(j + 1)).cwiseQuotient(D);
      } else {
        xs = (1.0 - tau) * start[k] + tau * end[k];
      }
      for (int c = 0; c < ph.n; ++c) z(state_index(k, i) + c) = clamp_into(xs(c), ph.lower(c), ph.upper(c));
      const StateGuess* g = guess ? &(*guess)[k] : nullptr;
      if (g && g->u.size()) {
        // The guess's controls, linear between its points, inside the bounds.
        const Eigen::Index M = g->tau.size();
        Eigen::Index j = std::upper_bound(g->tau.data(), g->tau.data() + M, tau) - g->tau.data() - 1;
        j = std::min<Eigen::Index>(std::max<Eigen::Index>(j, 0), M - 2);
        const double s = clamp_into((tau - g->tau(j)) / (g->tau(j + 1) - g->tau(j)), 0.0, 1.0);
        for (int c = 0; c < ph.m; ++c)
          z(control_index(k, i) + c) = clamp_into((1.0 - s) * g->u(c, j) + s * g->u(c, j + 1),
                                                  ph.lower(ph.n + c), ph.upper(ph.n + c));
      } else {
        for (int c = 0; c < ph.m; ++c)
          z(control_index(k, i) + c) = middle(ph.lower(ph.n + c), ph.upper(ph.n + c), 0.0);
      }
      normalize_groups(k, z.data() + control_index(k, i));
    }
  }
  return z;
}

Eigen::VectorXd Transcription::interpolate_from(const Transcription& other,
                                                const Eigen::VectorXd& x) const {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nvar_);
  for (int e = 0; e <= num_phases(); ++e)
    if (time_var_[e] >= 0) z(time_var_[e]) = x(other.time_var_[e]);
  for (size_t j = 0; j < free_.size(); ++j) z(param_var_[j]) = x(other.param_var_[j]);
  const Eigen::VectorXd p = other.parameters(x.data());
  const ParameterOverride guard(&p);
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    for (int i = 0; i < num_points(k); ++i) {
      Eigen::VectorXd xs, u;
      other.interpolate(k, x.data(), ph.tau_points(i), &xs, &u, nullptr);
      for (int c = 0; c < ph.n; ++c)
        z(state_index(k, i) + c) = clamp_into(xs(c), ph.lower(c), ph.upper(c));
      for (int c = 0; c < ph.m; ++c)
        z(control_index(k, i) + c) = clamp_into(u(c), ph.lower(ph.n + c), ph.upper(ph.n + c));
    }
  }
  return z;
}

double Transcription::point_weight(int k, int i) const {
  const Eigen::VectorXd& tn = phases_[k].tau_nodes;
  if (i % 2 == 1) return 4.0 * (tn(i / 2 + 1) - tn(i / 2)) / 6.0;
  const int j = i / 2;
  double q = 0.0;
  if (j > 0) q += (tn(j) - tn(j - 1)) / 6.0;
  if (j + 1 < num_nodes(k)) q += (tn(j + 1) - tn(j)) / 6.0;
  return q;
}

namespace {

// Piecewise-linear interpolation of the columns of `values` (given at the
// increasing abscissae `at`) at `tau`, constant beyond the ends.
void interpolate_columns(const Eigen::VectorXd& at, const Eigen::MatrixXd& values, double tau,
                         Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Index P = at.size();
  if (P == 1 || tau <= at(0)) {
    out = values.col(0);
    return;
  }
  if (tau >= at(P - 1)) {
    out = values.col(P - 1);
    return;
  }
  const Eigen::Index j = std::upper_bound(at.data(), at.data() + P, tau) - at.data() - 1;
  const double s = (tau - at(j)) / (at(j + 1) - at(j));
  out = (1.0 - s) * values.col(j) + s * values.col(j + 1);
}

}  // namespace

WarmStart Transcription::interpolate_multipliers(const Transcription& other,
                                                 const WarmStart& from) const {
  WarmStart w;
  w.lambda = Eigen::VectorXd::Zero(ncon_);
  w.z_lower = Eigen::VectorXd::Zero(nvar_);
  w.z_upper = Eigen::VectorXd::Zero(nvar_);
  for (int e = 0; e <= num_phases(); ++e) {
    const int nc = events_[e].num_constraints();
    w.lambda.segment(event_row_[e], nc) = from.lambda.segment(other.event_row_[e], nc);
    if (time_var_[e] >= 0) {
      w.z_lower(time_var_[e]) = from.z_lower(other.time_var_[e]);
      w.z_upper(time_var_[e]) = from.z_upper(other.time_var_[e]);
    }
  }
  for (size_t j = 0; j < free_.size(); ++j) {
    w.z_lower(param_var_[j]) = from.z_lower(other.param_var_[j]);
    w.z_upper(param_var_[j]) = from.z_upper(other.param_var_[j]);
  }
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& ph = phases_[k];
    const Phase& op = other.phases_[k];
    const int n = ph.n, Mo = other.num_nodes(k), Po = other.num_points(k);
    if (ph.order_row >= 0) w.lambda(ph.order_row) = from.lambda(op.order_row);
    // Defect multipliers as functions of the interval midpoints' τ.
    Eigen::VectorXd mid(Mo - 1);
    Eigen::MatrixXd mu(n, Mo - 1), eta(n, Mo - 1);
    for (int j = 0; j + 1 < Mo; ++j) {
      const double dtau = op.tau_nodes(j + 1) - op.tau_nodes(j);
      mid(j) = op.tau_points(2 * j + 1);
      mu.col(j) = from.lambda.segment(other.simpson_row(k, j), n);
      eta.col(j) = from.lambda.segment(other.hermite_row(k, j), n) / dtau;
    }
    for (int j = 0; j + 1 < num_nodes(k); ++j) {
      const double dtau = ph.tau_nodes(j + 1) - ph.tau_nodes(j);
      const double tau = ph.tau_points(2 * j + 1);
      interpolate_columns(mid, mu, tau, w.lambda.segment(simpson_row(k, j), n));
      interpolate_columns(mid, eta, tau, w.lambda.segment(hermite_row(k, j), n));
      w.lambda.segment(hermite_row(k, j), n) *= dtau;
    }
    // Path, unit-norm and bound multipliers as densities over the points.
    const int G = static_cast<int>(ph.groups.size());
    Eigen::MatrixXd gamma(ph.ng, Po), unit(G, Po), zl(ph.nz, Po), zu(ph.nz, Po);
    for (int i = 0; i < Po; ++i) {
      const double q = other.point_weight(k, i);
      if (ph.ng > 0) gamma.col(i) = from.lambda.segment(other.path_row(k, i), ph.ng) / q;
      if (G > 0) unit.col(i) = from.lambda.segment(other.unit_row(k, i), G) / q;
      zl.col(i) = from.z_lower.segment(other.state_index(k, i), ph.nz) / q;
      zu.col(i) = from.z_upper.segment(other.state_index(k, i), ph.nz) / q;
    }
    for (int i = 0; i < num_points(k); ++i) {
      const double q = point_weight(k, i), tau = ph.tau_points(i);
      if (ph.ng > 0) {
        interpolate_columns(op.tau_points, gamma, tau, w.lambda.segment(path_row(k, i), ph.ng));
        w.lambda.segment(path_row(k, i), ph.ng) *= q;
      }
      if (G > 0) {
        interpolate_columns(op.tau_points, unit, tau, w.lambda.segment(unit_row(k, i), G));
        w.lambda.segment(unit_row(k, i), G) *= q;
      }
      interpolate_columns(op.tau_points, zl, tau, w.z_lower.segment(state_index(k, i), ph.nz));
      interpolate_columns(op.tau_points, zu, tau, w.z_upper.segment(state_index(k, i), ph.nz));
      w.z_lower.segment(state_index(k, i), ph.nz) *= q;
      w.z_upper.segment(state_index(k, i), ph.nz) *= q;
    }
  }
  return w;
}

void Transcription::costates(const double* x, const double* lambda,
                             std::vector<Eigen::MatrixXd>* costate,
                             std::vector<Eigen::VectorXd>* nu) const {
  const int N = num_phases();
  nu->resize(N + 1);
  std::vector<EventEvaluation> ee(N + 1);
  const Eigen::VectorXd p = parameters(x);
  const ParameterOverride guard(&p);
  for (int e = 0; e <= N; ++e) {
    const int nc = events_[e].num_constraints();
    (*nu)[e] = Eigen::Map<const Eigen::VectorXd>(lambda + event_row_[e], nc);
    Eigen::VectorXd xm, xp;
    event_states(e, x, &xm, &xp);
    events_[e].evaluate(scaled_event_time(x, e), xm, xp, DerivativeOrder::kFirst, 1.0, nullptr,
                        &ee[e]);
  }
  costate->resize(N);
  for (int k = 0; k < N; ++k) {
    const Phase& ph = phases_[k];
    const int n = ph.n, M = num_nodes(k);
    const Eigen::VectorXd& tn = ph.tau_nodes;
    Eigen::MatrixXd& L = (*costate)[k];
    L.resize(n, num_points(k));
    for (int j = 0; j + 1 < M; ++j)
      L.col(2 * j + 1) = -Eigen::Map<const Eigen::VectorXd>(lambda + simpson_row(k, j), n);
    for (int j = 1; j + 1 < M; ++j) {
      const double a = tn(j) - tn(j - 1), b = tn(j + 1) - tn(j);
      L.col(2 * j) = (b * L.col(2 * j - 1) + a * L.col(2 * j + 1)) / (a + b);
    }
    // Phase ends from the event conditions with Φ̃ = φ̃ + ν̃ᵀψ̃.
    {
      const EventEvaluation& s = ee[k];
      const int nm = k > 0 ? phases_[k - 1].n : 0;
      const Eigen::RowVectorXd dPhi = s.dphi + (*nu)[k].transpose() * s.dpsi;
      L.col(0) = -dPhi.segment(1 + nm, n).transpose();
    }
    {
      const EventEvaluation& s = ee[k + 1];
      const Eigen::RowVectorXd dPhi = s.dphi + (*nu)[k + 1].transpose() * s.dpsi;
      L.col(num_points(k) - 1) = dPhi.segment(1, n).transpose();
    }
    if (!L.allFinite()) L.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace libopt::direct_internal
