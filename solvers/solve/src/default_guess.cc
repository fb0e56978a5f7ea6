// The guess solve() starts from when the caller gives none (see solve.h).
//
// Event states: every event's x⁻ and x⁺ (scaled by the state scale) solve
//   min Σ_k ‖x̃⁻_{k+1} − x̃⁺_k‖² / w_k + ε Σ ‖x̃ − x̃_ref‖²   s.t. ψ̃_e = 0 for all e,
// with w_k the phase's share of the total duration. The states then change
// as little as the constraints allow, and where they must change (a target
// radius, a burnout mass) they change in proportion to the phase durations,
// as a straight line in time would — never r = 0 for an unbounded Cartesian
// state. x̃_ref is the middle of a state's bounds (0 when unbounded) and ε
// small: it only settles states no constraint touches. The nonlinear
// constraints are met by SQP iterations on the equality-constrained
// least-squares problem (minimum-norm KKT solves).
//
// States are linear in time inside each phase, and the controls at each
// point minimise the scaled defect ‖(ẋ_guess − f(t, x, u)) T/D‖² within
// the control bounds (projected Gauss–Newton with a small pull towards the
// middle of the bounds), so the direct path starts from controls that fly
// roughly the guessed states. Unit-norm control groups stay on their
// sphere: the Gauss–Newton step is taken in its tangent space and the
// group renormalised (from equal components where nothing else is known).
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "libopt/scaling.h"
#include "libopt/solve.h"

namespace libopt {

namespace {

double middle(double lo, double hi) {
  if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
  if (std::isfinite(lo)) return std::max(lo, 0.0);
  if (std::isfinite(hi)) return std::min(hi, 0.0);
  return 0.0;
}

Eigen::VectorXd bound_or(const Eigen::VectorXd& b, int n, double fill) {
  return b.size() ? b : Eigen::VectorXd::Constant(n, fill);
}

struct EventLayout {
  std::vector<int> minus, plus;  // offset of x⁻ / x⁺ of each event in z (−1: none)
  int size = 0;
};

EventLayout layout(const OcpProblem& problem) {
  EventLayout l;
  const int N = problem.num_phases();
  l.minus.assign(N + 1, -1);
  l.plus.assign(N + 1, -1);
  for (int e = 0; e <= N; ++e) {
    if (e > 0) {
      l.minus[e] = l.size;
      l.size += problem.num_states(e - 1);
    }
    if (e < N) {
      l.plus[e] = l.size;
      l.size += problem.num_states(e);
    }
  }
  return l;
}

// Event states (scaled) by SQP on the minimum-change problem.
Eigen::VectorXd event_states(const OcpProblem& problem, const EventLayout& l) {
  const int N = problem.num_phases();
  const double T = problem.time_scale();
  const double total = problem.event_time(N).value - problem.event_time(0).value;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(l.size, l.size);
  Eigen::VectorXd ref(l.size), b = Eigen::VectorXd::Zero(l.size);
  constexpr double kReference = 1e-6;
  for (int k = 0; k < N; ++k) {
    const int n = problem.num_states(k);
    const PhaseOptions& o = problem.phase_options(k);
    const Eigen::VectorXd D = problem.state_scale(k);
    const Eigen::VectorXd lo = bound_or(o.state_lower, n, -INFINITY), hi = bound_or(o.state_upper, n, INFINITY);
    for (int i = 0; i < n; ++i) {
      const double r = middle(lo(i), hi(i)) / D(i);
      ref(l.plus[k] + i) = r;
      ref(l.minus[k + 1] + i) = r;
    }
    const double duration = problem.event_time(k + 1).value - problem.event_time(k).value;
    const double w = total > 0 ? std::max(duration / total, 1e-3) : 1.0;
    for (int i = 0; i < n; ++i) {
      const int a = l.plus[k] + i, z = l.minus[k + 1] + i;
      Q(a, a) += 1.0 / w;
      Q(z, z) += 1.0 / w;
      Q(a, z) -= 1.0 / w;
      Q(z, a) -= 1.0 / w;
    }
  }
  Q.diagonal().array() += kReference;
  b = kReference * ref;
  int rows = 0;
  for (int e = 0; e <= N; ++e) rows += problem.event(e).num_constraints();
  // Start from the start event's state (minimum-norm Gauss–Newton from the
  // reference), carried to every later event of the same dimension: the
  // reference itself (e.g. r = 0) may be where a constraint is singular.
  Eigen::VectorXd z = ref;
  {
    const ScaledEvent ev(problem, 0);
    const int n0 = ev.num_plus();
    Eigen::VectorXd x0 = z.segment(l.plus[0], n0);
    EventEvaluation out;
    for (int it = 0; it < 30; ++it) {
      ev.evaluate(problem.event_time(0).value / T, Eigen::VectorXd(), x0, DerivativeOrder::kFirst, 1.0, nullptr, &out);
      if (!out.finite || out.psi.lpNorm<Eigen::Infinity>() < 1e-13) break;
      const Eigen::VectorXd step = out.dpsi.middleCols(1, n0).completeOrthogonalDecomposition().solve(out.psi);
      if (!step.allFinite()) break;
      x0 -= step;
    }
    for (int e = 0; e <= N; ++e) {
      if (l.minus[e] >= 0 && problem.num_states(e - 1) == n0) z.segment(l.minus[e], n0) = x0;
      if (l.plus[e] >= 0 && problem.num_states(e) == n0) z.segment(l.plus[e], n0) = x0;
    }
  }
  for (int it = 0; it < 40; ++it) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, l.size);
    Eigen::VectorXd c(rows);
    int r = 0;
    for (int e = 0; e <= N; ++e) {
      const ScaledEvent ev(problem, e);
      const int nm = ev.num_minus(), np = ev.num_plus(), nc = ev.num_constraints();
      const Eigen::VectorXd xm = nm ? Eigen::VectorXd(z.segment(l.minus[e], nm)) : Eigen::VectorXd();
      const Eigen::VectorXd xp = np ? Eigen::VectorXd(z.segment(l.plus[e], np)) : Eigen::VectorXd();
      EventEvaluation out;
      ev.evaluate(problem.event_time(e).value / T, xm, xp, DerivativeOrder::kFirst, 1.0, nullptr, &out);
      if (!out.finite) return z;  // keep the last finite point: the solver reports the rest
      c.segment(r, nc) = out.psi;
      if (nm) A.block(r, l.minus[e], nc, nm) = out.dpsi.middleCols(1, nm);
      if (np) A.block(r, l.plus[e], nc, np) = out.dpsi.middleCols(1 + nm, np);
      r += nc;
    }
    // KKT of min ½zᵀQz − bᵀz s.t. A z = A z_k − c (linearised ψ = 0).
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(l.size + rows, l.size + rows);
    K.topLeftCorner(l.size, l.size) = Q;
    K.topRightCorner(l.size, rows) = A.transpose();
    K.bottomLeftCorner(rows, l.size) = A;
    Eigen::VectorXd rhs(l.size + rows);
    rhs.head(l.size) = b;
    rhs.tail(rows) = A * z - c;
    const Eigen::VectorXd sol = K.completeOrthogonalDecomposition().solve(rhs);
    const Eigen::VectorXd next = sol.head(l.size);
    if (!next.allFinite()) return z;
    const double change = (next - z).lpNorm<Eigen::Infinity>();
    z = next;
    if (change < 1e-12 * (1.0 + z.lpNorm<Eigen::Infinity>()) && c.lpNorm<Eigen::Infinity>() < 1e-10) break;
  }
  return z;
}

// Scales each unit-norm group of `u` to norm 1 (equal components if zero).
void normalize_groups(const PhaseOptions& o, Eigen::VectorXd* u) {
  for (const std::vector<int>& g : o.unit_vector_controls) {
    double norm = 0.0;
    for (int c : g) norm += (*u)(c) * (*u)(c);
    norm = std::sqrt(norm);
    for (int c : g) (*u)(c) = norm > 0 ? (*u)(c) / norm : 1.0 / std::sqrt(static_cast<double>(g.size()));
  }
}

// Columns spanning the directions u may move in: unit vectors of the
// ungrouped controls, each group's tangent space at u_g (|u_g| = 1).
Eigen::MatrixXd free_directions(const PhaseOptions& o, const Eigen::VectorXd& u) {
  const Eigen::Index nu = u.size();
  std::vector<bool> grouped(static_cast<size_t>(nu), false);
  Eigen::Index r = nu;
  for (const std::vector<int>& g : o.unit_vector_controls) {
    for (int c : g) grouped[c] = true;
    --r;
  }
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nu, r);
  Eigen::Index col = 0;
  for (Eigen::Index c = 0; c < nu; ++c)
    if (!grouped[c]) B(c, col++) = 1.0;
  for (const std::vector<int>& g : o.unit_vector_controls) {
    const Eigen::Index k = static_cast<Eigen::Index>(g.size());
    Eigen::MatrixXd v(k, 1);
    for (Eigen::Index a = 0; a < k; ++a) v(a, 0) = u(g[a]);
    // Householder QR of u_g: Q's other columns are orthonormal and ⟂ u_g.
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(v).householderQ();
    for (Eigen::Index j = 1; j < k; ++j, ++col)
      for (Eigen::Index a = 0; a < k; ++a) B(g[a], col) = Q(a, j);
  }
  return B;
}

// Controls that best fly the guessed state rate at one point.
Eigen::VectorXd fit_control(const OcpProblem& problem, int k, double t, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& xdot, const Eigen::VectorXd& start) {
  const PhaseModel& m = problem.phase(k);
  const PhaseOptions& o = problem.phase_options(k);
  const int n = m.num_states(), nu = m.num_controls();
  const Eigen::VectorXd lo = bound_or(o.control_lower, nu, -INFINITY), hi = bound_or(o.control_upper, nu, INFINITY);
  const Eigen::VectorXd w = problem.time_scale() * problem.state_scale(k).cwiseInverse();
  Eigen::VectorXd mid(nu);
  for (int c = 0; c < nu; ++c) mid(c) = middle(lo(c), hi(c));
  Eigen::VectorXd u = start;
  const bool groups = !o.unit_vector_controls.empty();
  if (groups) normalize_groups(o, &u);
  constexpr double kPull = 1e-6;
  for (int it = 0; it < 20; ++it) {
    PhaseEvaluation e;
    m.evaluate(t, x, u, problem.parameters(), DerivativeOrder::kFirst, PhaseVariables::kControls, nullptr, &e);
    if (!e.finite) break;
    const Eigen::VectorXd r = (e.f - xdot).cwiseProduct(w);
    const Eigen::MatrixXd J = w.asDiagonal() * e.df;  // n × nu
    Eigen::MatrixXd H = J.transpose() * J;
    H.diagonal().array() += kPull + 1e-9 * (1.0 + H.diagonal().maxCoeff());
    const Eigen::VectorXd g = J.transpose() * r + kPull * (u - mid);
    Eigen::VectorXd step;
    if (groups) {
      const Eigen::MatrixXd B = free_directions(o, u);
      step = B * (-(B.transpose() * H * B).ldlt().solve(B.transpose() * g));
    } else {
      step = -H.ldlt().solve(g);
    }
    if (!step.allFinite()) break;
    // Angles: no step beyond a radian at a time.
    const double big = step.lpNorm<Eigen::Infinity>();
    if (big > 1.0) step /= big;
    Eigen::VectorXd next = (u + step).cwiseMax(lo).cwiseMin(hi);
    if (groups) normalize_groups(o, &next);
    const double change = (next - u).lpNorm<Eigen::Infinity>();
    u = next;
    if (change < 1e-10 * (1.0 + u.lpNorm<Eigen::Infinity>())) break;
    (void)n;
  }
  return u;
}


// Components of each phase's states that no later event gives a value
// (e.g. a speed left free at the end): free[k][i]. Backwards from the end:
// a component is free at an event when no constraint row involves it, or
// when every row that does is the plain continuity x⁺_i − x⁻_i (then it is
// free iff it is free in the next phase).
std::vector<std::vector<bool>> free_components(const OcpProblem& problem, const Eigen::VectorXd& z,
                                               const EventLayout& l) {
  const int N = problem.num_phases();
  std::vector<std::vector<bool>> out(N);
  for (int e = N; e >= 1; --e) {
    const int k = e - 1, n = problem.num_states(k);
    out[k].assign(n, false);
    const ScaledEvent ev(problem, e);
    const int nm = ev.num_minus(), np = ev.num_plus();
    const Eigen::VectorXd xm = z.segment(l.minus[e], nm);
    const Eigen::VectorXd xp = np ? Eigen::VectorXd(z.segment(l.plus[e], np)) : Eigen::VectorXd();
    EventEvaluation o;
    ev.evaluate(problem.event_time(e).value / problem.time_scale(), xm, xp, DerivativeOrder::kFirst, 1.0, nullptr, &o);
    if (!o.finite) continue;
    const Eigen::MatrixXd Am = o.dpsi.middleCols(1, nm), Ap = o.dpsi.middleCols(1 + nm, np);
    for (int i = 0; i < n; ++i) {
      bool involved = false, continuity_only = true;
      for (Eigen::Index r = 0; r < Am.rows(); ++r) {
        if (Am(r, i) == 0.0) continue;
        involved = true;
        // A continuity row: x⁻_i and x⁺_i with opposite coefficients, nothing else.
        const bool same = i < np && Ap(r, i) == -Am(r, i) && o.dpsi(r, 0) == 0.0 &&
                          Am.row(r).cwiseAbs().sum() == std::abs(Am(r, i)) &&
                          Ap.row(r).cwiseAbs().sum() == std::abs(Ap(r, i));
        continuity_only = continuity_only && same;
      }
      out[k][i] = !involved || (continuity_only && e < N && i < static_cast<int>(out[e].size()) && out[e][i]);
    }
  }
  return out;
}

// Integrates the free components of phase k's guess through its points
// (RK4 sub-steps, controls and the other states linear between points).
void simulate_free(const OcpProblem& problem, int k, const std::vector<bool>& free, const Eigen::VectorXd& tau,
                   double ta, double tb, Eigen::MatrixXd* x, const Eigen::MatrixXd& u) {
  const PhaseModel& m = problem.phase(k);
  if (!(tb > ta)) return;
  auto rate = [&](double t, const Eigen::VectorXd& xs, const Eigen::VectorXd& us, Eigen::VectorXd* f) {
    PhaseEvaluation e;
    m.evaluate(t, xs, us, problem.parameters(), DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &e);
    *f = e.f;
    return e.finite;
  };
  constexpr int kSubsteps = 8;
  for (Eigen::Index j = 0; j + 1 < tau.size(); ++j) {
    Eigen::VectorXd xs = x->col(j);
    const double h = (tau(j + 1) - tau(j)) * (tb - ta) / kSubsteps;
    for (int s = 0; s < kSubsteps; ++s) {
      auto at = [&](double w, const Eigen::VectorXd& y) {  // w ∈ [0, 1] across the interval
        Eigen::VectorXd full = (1 - w) * x->col(j) + w * x->col(j + 1);
        for (size_t i = 0; i < free.size(); ++i)
          if (free[i]) full(i) = y(i);
        return full;
      };
      const double w0 = double(s) / kSubsteps, dw = 1.0 / kSubsteps;
      const double t0 = ta + (tau(j) + w0 * (tau(j + 1) - tau(j))) * (tb - ta);
      auto uu = [&](double w) { return Eigen::VectorXd((1 - w) * u.col(j) + w * u.col(j + 1)); };
      Eigen::VectorXd k1, k2, k3, k4;
      if (!rate(t0, at(w0, xs), uu(w0), &k1) || !rate(t0 + h / 2, at(w0 + dw / 2, xs + h / 2 * k1), uu(w0 + dw / 2), &k2) ||
          !rate(t0 + h / 2, at(w0 + dw / 2, xs + h / 2 * k2), uu(w0 + dw / 2), &k3) ||
          !rate(t0 + h, at(w0 + dw, xs + h * k3), uu(w0 + dw), &k4))
        return;  // leave the rest of the phase as it was
      const Eigen::VectorXd next = xs + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (!next.allFinite()) return;
      xs = next;
    }
    for (size_t i = 0; i < free.size(); ++i)
      if (free[i]) (*x)(static_cast<Eigen::Index>(i), j + 1) = xs(static_cast<Eigen::Index>(i));
  }
}

}  // namespace

Guess default_guess(const OcpProblem& problem, int points) {
  const std::string why = problem.validate();
  if (!why.empty()) throw std::invalid_argument("default_guess: invalid problem: " + why);
  if (points < 2) throw std::invalid_argument("default_guess: points per phase must be at least 2");
  const int N = problem.num_phases();
  const EventLayout l = layout(problem);
  const Eigen::VectorXd z = event_states(problem, l);
  const std::vector<std::vector<bool>> free = free_components(problem, z, l);
  Guess g;
  g.event_times.resize(N + 1);
  for (int e = 0; e <= N; ++e) g.event_times(e) = problem.event_time(e).value;
  for (int k = 0; k < N; ++k) {
    const int n = problem.num_states(k), nu = problem.num_controls(k);
    const PhaseOptions& o = problem.phase_options(k);
    const Eigen::VectorXd D = problem.state_scale(k);
    const Eigen::VectorXd lo = bound_or(o.state_lower, n, -INFINITY), hi = bound_or(o.state_upper, n, INFINITY);
    const Eigen::VectorXd xa = z.segment(l.plus[k], n).cwiseProduct(D);
    const Eigen::VectorXd xb = z.segment(l.minus[k + 1], n).cwiseProduct(D);
    const double ta = g.event_times(k), tb = g.event_times(k + 1);
    GuessPhase p;
    p.tau = Eigen::VectorXd::LinSpaced(points, 0.0, 1.0);
    p.x.resize(n, points);
    p.u.resize(nu, points);
    const Eigen::VectorXd xdot = tb > ta ? Eigen::VectorXd((xb - xa) / (tb - ta)) : Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd clo = bound_or(o.control_lower, nu, -INFINITY), chi = bound_or(o.control_upper, nu, INFINITY);
    Eigen::VectorXd u(nu);
    for (int c = 0; c < nu; ++c) u(c) = middle(clo(c), chi(c));
    normalize_groups(o, &u);
    for (int j = 0; j < points; ++j) {
      const double s = p.tau(j);
      p.x.col(j) = ((1.0 - s) * xa + s * xb).cwiseMax(lo).cwiseMin(hi);
      if (nu > 0) u = fit_control(problem, k, ta + s * (tb - ta), p.x.col(j), xdot, u);
      p.u.col(j) = u;
    }
    // States no event pins (a free final speed, a range angle) follow the
    // dynamics instead of staying constant; the controls are fitted again
    // to the rates of the states so obtained. A few rounds settle it.
    const bool any_free = std::find(free[k].begin(), free[k].end(), true) != free[k].end();
    if (k > 0) {
      // Free components run on from where the previous phase left them.
      const Eigen::MatrixXd& prev = g.phases[k - 1].x;
      for (int i = 0; i < n && i < static_cast<int>(free[k - 1].size()); ++i)
        if (free[k - 1][i] && free[k][i]) p.x(i, 0) = prev(i, prev.cols() - 1);
    }
    for (int round = 0; round < 4 && any_free && nu > 0; ++round) {
      simulate_free(problem, k, free[k], p.tau, ta, tb, &p.x, p.u);
      for (int j = 0; j < points; ++j) {
        const int a = std::max(j - 1, 0), b = std::min(j + 1, points - 1);
        const double dt = (p.tau(b) - p.tau(a)) * (tb - ta);
        const Eigen::VectorXd rate = dt > 0 ? Eigen::VectorXd((p.x.col(b) - p.x.col(a)) / dt) : xdot;
        p.u.col(j) = fit_control(problem, k, ta + p.tau(j) * (tb - ta), p.x.col(j), rate, p.u.col(j));
      }
    }
    if (any_free && nu == 0) simulate_free(problem, k, free[k], p.tau, ta, tb, &p.x, p.u);
    for (int j = 0; j < points; ++j) p.x.col(j) = p.x.col(j).cwiseMax(lo).cwiseMin(hi);
    g.phases.push_back(std::move(p));
  }
  return g;
}

Guess with_fitted_controls(const OcpProblem& problem, Guess guess) {
  const int N = std::min<int>(problem.num_phases(), static_cast<int>(guess.phases.size()));
  for (int k = 0; k < N; ++k) {
    GuessPhase& p = guess.phases[k];
    const int n = problem.num_states(k), nu = problem.num_controls(k);
    const Eigen::Index M = p.x.cols();
    if (nu == 0 || p.u.size() || p.x.rows() != n || M < 2) continue;
    const Eigen::VectorXd tau = guess.phase_tau(k);
    if (tau.size() != M) continue;
    // The guess's own event times where it has them, else the problem's.
    const bool own = guess.event_times.size() > k + 1;
    const double t0 = own ? guess.event_times(k) : problem.event_time(k).value;
    const double t1 = own ? guess.event_times(k + 1) : problem.event_time(k + 1).value;
    const PhaseOptions& o = problem.phase_options(k);
    const Eigen::VectorXd clo = bound_or(o.control_lower, nu, -INFINITY), chi = bound_or(o.control_upper, nu, INFINITY);
    Eigen::VectorXd u(nu);
    for (int c = 0; c < nu; ++c) u(c) = middle(clo(c), chi(c));
    normalize_groups(o, &u);
    p.u.resize(nu, M);
    for (Eigen::Index j = 0; j < M; ++j) {
      const Eigen::Index a = std::max<Eigen::Index>(j - 1, 0), b = std::min<Eigen::Index>(j + 1, M - 1);
      const double dt = (tau(b) - tau(a)) * (t1 - t0);
      const Eigen::VectorXd rate = dt > 0 ? Eigen::VectorXd((p.x.col(b) - p.x.col(a)) / dt) : Eigen::VectorXd::Zero(n);
      u = fit_control(problem, k, t0 + tau(j) * (t1 - t0), p.x.col(j), rate, u);
      p.u.col(j) = u;
    }
  }
  return guess;
}

}  // namespace libopt
