// Verification of a trajectory against its statement (see libopt/verify.h).
#include "libopt/verify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "control_history.h"
#include "event_jump.h"
#include "libopt/scaling.h"
#include "libopt/solvers/ode_integrator.h"

namespace libopt {

namespace {

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

bool finite_all(const Eigen::VectorXd& v) { return v.size() > 0 && v.allFinite(); }

// Adds a check "value ≤ threshold" (NaN fails).
void add(Verification* v, std::string name, double value, double threshold, std::string detail) {
  VerificationCheck c{std::move(name), value, threshold, value <= threshold, std::move(detail)};
  v->checks.push_back(std::move(c));
}

// The event's state just before (end of phase e−1) and after (start of phase e).
void event_states(const OcpTrajectory& tr, int e, Eigen::VectorXd* xm, Eigen::VectorXd* xp) {
  const int N = static_cast<int>(tr.phases.size());
  *xm = e > 0 ? Eigen::VectorXd(tr.phases[e - 1].x.col(tr.phases[e - 1].x.cols() - 1))
              : Eigen::VectorXd();
  *xp = e < N ? Eigen::VectorXd(tr.phases[e].x.col(0)) : Eigen::VectorXd();
}

std::string check_shape(const OcpProblem& problem, const OcpTrajectory& tr) {
  const int N = problem.num_phases();
  if (static_cast<int>(tr.phases.size()) != N) return "the trajectory's phase count differs from the problem's";
  if (tr.event_times.size() != N + 1) return "the trajectory needs one event time per event";
  for (int k = 0; k < N; ++k) {
    const PhaseTrajectory& p = tr.phases[k];
    const Eigen::Index P = p.t.size();
    if (P < 1 || p.x.rows() != problem.num_states(k) || p.x.cols() != P ||
        p.u.rows() != problem.num_controls(k) || p.u.cols() != P)
      return "phase " + std::to_string(k) + " of the trajectory does not fit the problem";
    if (!p.x.allFinite() || !p.u.allFinite() || !p.t.allFinite())
      return "phase " + std::to_string(k) + " of the trajectory has NaN or Inf states or controls";
  }
  return "";
}

void check_events(const OcpProblem& problem, const OcpTrajectory& tr, const VerifyTolerances& tol,
                  Verification* v) {
  double worst = 0.0;
  std::string where = "none";
  for (int e = 0; e < problem.num_events(); ++e) {
    const ScaledEvent ev(problem, e);
    Eigen::VectorXd xm, xp;
    event_states(tr, e, &xm, &xp);
    const Eigen::VectorXd sm = e > 0 ? Eigen::VectorXd(xm.cwiseQuotient(problem.state_scale(e - 1))) : xm;
    const Eigen::VectorXd sp = e < problem.num_phases() ? Eigen::VectorXd(xp.cwiseQuotient(problem.state_scale(e))) : xp;
    EventEvaluation out;
    ev.evaluate(tr.event_times(e) / problem.time_scale(), sm, sp, DerivativeOrder::kValue, 1.0,
                nullptr, &out);
    for (Eigen::Index i = 0; i < out.psi.size(); ++i) {
      const double a = std::isfinite(out.psi(i)) ? std::abs(out.psi(i)) : INFINITY;
      if (a >= worst) {
        worst = a;
        where = problem.event_name(e) + " psi[" + std::to_string(i) + "]";
      }
    }
  }
  add(v, "event_residual", worst, tol.event_residual, "largest at " + where + " (scaled)");
}

void check_path_and_bounds(const OcpProblem& problem, const OcpTrajectory& tr,
                           const VerifyTolerances& tol, Verification* v) {
  double g_worst = -INFINITY, b_worst = 0.0, n_worst = 0.0;
  std::string g_where = "none", b_where = "none", n_where = "none";
  bool any_g = false, any_b = false, any_n = false;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const PhaseModel& m = problem.phase(k);
    const PhaseOptions& o = problem.phase_options(k);
    const PhaseTrajectory& p = tr.phases[k];
    any_b = any_b || o.state_lower.size() || o.state_upper.size() || o.control_lower.size() ||
            o.control_upper.size();
    for (Eigen::Index j = 0; j < p.t.size(); ++j) {
      if (m.num_path_constraints() > 0) {
        any_g = true;
        PhaseEvaluation e;
        m.evaluate(p.t(j), p.x.col(j), p.u.col(j), problem.parameters(), DerivativeOrder::kValue,
                   PhaseVariables::kAll, nullptr, &e);
        for (Eigen::Index i = 0; i < e.g.size(); ++i) {
          const double g = std::isfinite(e.g(i)) ? e.g(i) : INFINITY;
          if (g > g_worst) {
            g_worst = g;
            g_where = "phase " + std::to_string(k) + " g[" + std::to_string(i) + "] at t = " + fmt("%.6g s", p.t(j));
          }
        }
      }
      auto bound = [&](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& x,
                       const char* what) {
        for (Eigen::Index i = 0; i < x.size(); ++i) {
          double viol = 0.0;
          if (lo.size() && std::isfinite(lo(i))) viol = std::max(viol, (lo(i) - x(i)) / (1.0 + std::abs(lo(i))));
          if (hi.size() && std::isfinite(hi(i))) viol = std::max(viol, (x(i) - hi(i)) / (1.0 + std::abs(hi(i))));
          if (viol > b_worst) {
            b_worst = viol;
            b_where = "phase " + std::to_string(k) + " " + what + "[" + std::to_string(i) + "] at t = " + fmt("%.6g s", p.t(j));
          }
        }
      };
      bound(o.state_lower, o.state_upper, p.x.col(j), "x");
      bound(o.control_lower, o.control_upper, p.u.col(j), "u");
      // Unit-norm groups: | |u_g| − 1 | (NaN fails).
      for (size_t a = 0; a < o.unit_vector_controls.size(); ++a) {
        any_n = true;
        double sq = 0.0;
        for (int c : o.unit_vector_controls[a]) sq += p.u(c, j) * p.u(c, j);
        const double d = std::abs(std::sqrt(sq) - 1.0);
        if (!(d <= n_worst)) {
          n_worst = std::isfinite(d) ? d : INFINITY;
          n_where = "phase " + std::to_string(k) + " unit_vector_controls[" + std::to_string(a) + "] at t = " +
                    fmt("%.6g s", p.t(j));
        }
      }
    }
  }
  if (any_n) add(v, "unit_vectors", n_worst, tol.bound, "largest | |u_g| - 1 | at " + n_where);
  if (any_g) add(v, "path_constraints", g_worst, tol.path_constraint, "largest g at " + g_where);
  if (any_b) add(v, "bounds", b_worst, tol.bound, "largest violation at " + b_where);
}

// ∂f/∂t and ∂L/∂t vanish at every point: H̃ is then constant along the phase.
bool autonomous(const OcpProblem& problem, int k, const PhaseTrajectory& p) {
  const PhaseModel& m = problem.phase(k);
  const int n = m.num_states(), nu = m.num_controls();
  for (Eigen::Index j = 0; j < p.t.size(); ++j) {
    PhaseEvaluation e;
    m.evaluate(p.t(j), p.x.col(j), p.u.col(j), problem.parameters(), DerivativeOrder::kFirst,
               PhaseVariables::kAll, nullptr, &e);
    const double scale = 1.0 + e.f.cwiseAbs().maxCoeff() + std::abs(e.L);
    if (e.df.col(n + nu).cwiseAbs().maxCoeff() > 1e-12 * scale || std::abs(e.dL(n + nu)) > 1e-12 * scale)
      return false;
  }
  return true;
}

void check_hamiltonian(const OcpProblem& problem, const OcpTrajectory& tr, const VerifyTolerances& tol,
                       Verification* v) {
  const int N = problem.num_phases();
  for (int k = 0; k < N; ++k)
    if (!finite_all(tr.phases[k].H)) return;  // no Hamiltonian (direct path): nothing to check
  double spread = 0.0;
  std::string spread_where = "no autonomous phase";
  for (int k = 0; k < N; ++k) {
    const PhaseTrajectory& p = tr.phases[k];
    if (!autonomous(problem, k, p)) continue;
    const double s = p.H.maxCoeff() - p.H.minCoeff();
    if (s >= spread) {
      spread = s;
      spread_where = "phase " + std::to_string(k) + " (" + problem.phase_options(k).name + ")";
    }
  }
  add(v, "hamiltonian_spread", spread, tol.hamiltonian_spread,
      "largest max - min of scaled H in " + spread_where);
  // Transversality at every free event time, from the trajectory's own H
  // and the event multipliers (independent of how the solver wrote it).
  const bool have_nu = static_cast<int>(tr.multipliers.size()) == problem.num_events();
  double worst = 0.0;
  std::string where = "no free event time";
  bool any = false;
  for (int e = 0; e <= N && have_nu; ++e) {
    if (!problem.event_time(e).free) continue;
    any = true;
    const ScaledEvent ev(problem, e);
    Eigen::VectorXd xm, xp;
    event_states(tr, e, &xm, &xp);
    if (e > 0) xm = xm.cwiseQuotient(problem.state_scale(e - 1));
    if (e < N) xp = xp.cwiseQuotient(problem.state_scale(e));
    EventEvaluation out;
    const Eigen::VectorXd& nu = tr.multipliers[e];
    if (nu.size() != ev.num_constraints()) continue;
    ev.evaluate(tr.event_times(e) / problem.time_scale(), xm, xp, DerivativeOrder::kFirst, 1.0, &nu, &out);
    const double dPhi_dt = out.dphi(0) + nu.dot(out.dpsi.col(0));
    const double Hm = e > 0 ? tr.phases[e - 1].H(tr.phases[e - 1].H.size() - 1) : 0.0;
    const double Hp = e < N ? tr.phases[e].H(0) : 0.0;
    const double r = std::abs(Hm - Hp + dPhi_dt);
    if (!(r <= worst)) {
      worst = std::isfinite(r) ? r : INFINITY;
      where = problem.event_name(e);
    }
  }
  if (any) add(v, "transversality", worst, tol.transversality, "largest at " + where);
  // Legendre–Clebsch on the controls off their bounds; for unit-norm
  // groups the trajectory's Huu_min is the Lagrangian's Hessian on the
  // spheres' tangent spaces (see ControlSolution::reduced_hessian).
  double curvature = INFINITY;
  std::string cwhere = "every control at a bound";
  for (int k = 0; k < N; ++k) {
    const PhaseTrajectory& p = tr.phases[k];
    for (Eigen::Index j = 0; j < p.Huu_min.size(); ++j)
      if (p.Huu_min(j) < curvature || std::isnan(p.Huu_min(j))) {
        curvature = p.Huu_min(j);
        cwhere = "phase " + std::to_string(k) + " at t = " + fmt("%.6g s", p.t(j));
      }
  }
  bool controls = false;
  for (int k = 0; k < N; ++k) controls = controls || problem.num_controls(k) > 0;
  if (controls && std::isfinite(curvature)) {
    // Reported as "−curvature ≤ −min": the check passes when H_uu exceeds the minimum.
    VerificationCheck c{"legendre_clebsch", curvature, tol.min_curvature, curvature > tol.min_curvature,
                        "smallest eigenvalue of scaled H_uu (on the tangent spaces of unit-norm groups; "
                        "must exceed the threshold), at " + cwhere};
    v->checks.push_back(std::move(c));
  }
}

void check_resimulation(const OcpProblem& problem, const OcpTrajectory& tr, const VerifyTolerances& tol,
                        Verification* v) {
  const int N = problem.num_phases();
  Eigen::VectorXd x = tr.phases[0].x.col(0);
  double worst = 0.0, g_worst = -INFINITY;
  std::string where = "none", g_where = "none", failure;
  bool any_g = false;
  v->resimulated.assign(N, {});
  v->resimulated_end_states.assign(N, {});
  for (int k = 0; k < N && failure.empty(); ++k) {
    const PhaseModel& m = problem.phase(k);
    const PhaseTrajectory& p = tr.phases[k];
    const Eigen::VectorXd D = problem.state_scale(k);
    if (k > 0) {
      // Through the event's jump: x⁺ from ψ(t, x⁻, x⁺) = 0 given x⁻.
      std::string why;
      Eigen::VectorXd xp = p.x.col(0);
      if (!solve_event_jump(problem, k, tr.event_times(k), x, &xp, &why)) {
        failure = "jump at " + problem.event_name(k) + ": " + why;
        break;
      }
      x = xp;
    }
    const double t0 = tr.event_times(k), t1 = tr.event_times(k + 1);
    const ControlHistory u(problem, k, p);
    PhaseTrajectory& dense = v->resimulated[k];
    const int P = std::max(2, tol.resimulation_points_per_phase);
    std::vector<double> times;
    for (int i = 1; i < P; ++i) times.push_back(t0 + (t1 - t0) * i / (P - 1));
    Eigen::VectorXd xs = x.cwiseQuotient(D);
    if (t1 > t0) {
      const OdeRhs rhs = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
        PhaseEvaluation e;
        m.evaluate(t, z.cwiseProduct(D), u(t), problem.parameters(), DerivativeOrder::kValue,
                   PhaseVariables::kAll, nullptr, &e);
        dz = e.f.cwiseQuotient(D);
        return true;
      };
      OdeOptions o;
      o.rtol = tol.resimulation_rtol;
      o.atol = tol.resimulation_atol;
      o.max_steps = 1000000;
      // Stop at every trajectory point: the control interpolant's knots.
      o.discontinuities.assign(p.t.data(), p.t.data() + p.t.size());
      const OdeResult r = integrate(rhs, t0, xs, times, o);
      if (r.status != Status::kConverged) {
        failure = "phase " + std::to_string(k) + ": " + r.message;
        break;
      }
      dense.t.resize(P);
      dense.x.resize(x.size(), P);
      dense.u.resize(m.num_controls(), P);
      dense.t(0) = t0;
      dense.x.col(0) = x;
      for (int i = 1; i < P; ++i) {
        dense.t(i) = r.times[i - 1];
        dense.x.col(i) = r.states[i - 1].cwiseProduct(D);
      }
      for (int i = 0; i < P; ++i) dense.u.col(i) = u(dense.t(i));
      xs = r.states.back();
    }
    x = xs.cwiseProduct(D);
    v->resimulated_end_states[k] = x;
    const Eigen::VectorXd err = (x - p.x.col(p.x.cols() - 1)).cwiseQuotient(D).cwiseAbs();
    Eigen::Index i = 0;
    const double e = err.size() ? err.maxCoeff(&i) : 0.0;
    if (!(e <= worst)) {
      worst = std::isfinite(e) ? e : INFINITY;
      where = "end of phase " + std::to_string(k) + ", " + problem.state_name(k, static_cast<int>(i)) +
              " off by " + fmt("%.4g", x(i) - p.x(i, p.x.cols() - 1));
    }
    if (m.num_path_constraints() > 0) {
      any_g = true;
      dense.g.resize(m.num_path_constraints(), dense.t.size());
      for (Eigen::Index j = 0; j < dense.t.size(); ++j) {
        PhaseEvaluation pe;
        m.evaluate(dense.t(j), dense.x.col(j), dense.u.col(j), problem.parameters(), DerivativeOrder::kValue,
                   PhaseVariables::kAll, nullptr, &pe);
        dense.g.col(j) = pe.g;
        for (Eigen::Index c = 0; c < pe.g.size(); ++c)
          if (pe.g(c) > g_worst || std::isnan(pe.g(c))) {
            g_worst = std::isnan(pe.g(c)) ? INFINITY : pe.g(c);
            g_where = "phase " + std::to_string(k) + " g[" + std::to_string(c) + "] at t = " + fmt("%.6g s", dense.t(j));
          }
      }
    }
  }
  if (!failure.empty()) {
    add(v, "resimulation", INFINITY, tol.resimulation, "re-simulation failed: " + failure);
    return;
  }
  add(v, "resimulation", worst, tol.resimulation,
      "largest phase-end state error over the state scale, at " + where);
  if (any_g)
    add(v, "resimulated_path_constraints", g_worst, tol.resimulated_path_constraint,
        "largest g on the dense re-simulation at " + g_where);
}

// ∫ of the values `v` at the increasing times `t`: quadratic through
// consecutive point triples (exact for quadratics on any spacing), the
// last interval of an odd count from the last triple.
double integrate(const Eigen::VectorXd& t, const Eigen::VectorXd& v) {
  const Eigen::Index P = t.size();
  if (P < 2) return 0.0;
  if (P == 2) return 0.5 * (t(1) - t(0)) * (v(0) + v(1));
  // ∫_{t0}^{b} of the quadratic through (t0,v0), (t1,v1), (t2,v2).
  auto part = [](double t0, double t1, double t2, double v0, double v1, double v2, double a, double b) {
    // Lagrange basis integrals by 3-point Gauss on [a, b] (exact for quadratics).
    const double c = 0.5 * (a + b), r = 0.5 * (b - a), g = std::sqrt(0.6);
    const double xs[3] = {c - g * r, c, c + g * r}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = xs[i];
      const double q = v0 * (x - t1) * (x - t2) / ((t0 - t1) * (t0 - t2)) +
                       v1 * (x - t0) * (x - t2) / ((t1 - t0) * (t1 - t2)) +
                       v2 * (x - t0) * (x - t1) / ((t2 - t0) * (t2 - t1));
      sum += w[i] * q;
    }
    return r * sum;
  };
  double total = 0.0;
  Eigen::Index i = 0;
  for (; i + 2 < P; i += 2) total += part(t(i), t(i + 1), t(i + 2), v(i), v(i + 1), v(i + 2), t(i), t(i + 2));
  if (i + 1 < P)  // one interval left
    total += part(t(i - 1), t(i), t(i + 1), v(i - 1), v(i), v(i + 1), t(i), t(i + 1));
  return total;
}

// dJ/dp of every parameter at `problem`'s values (see parameter_gradient).
bool gradient_at(const OcpProblem& problem, const OcpTrajectory& tr, Eigen::VectorXd* out) {
  const int N = problem.num_phases();
  bool costates = static_cast<int>(tr.nu.size()) == problem.num_events();
  for (int k = 0; k < N; ++k) {
    const PhaseTrajectory& ph = tr.phases[k];
    costates = costates && ph.lambda.rows() == problem.num_states(k) && ph.lambda.cols() == ph.t.size() &&
               ph.lambda.allFinite();
  }
  if (!costates) return false;
  const int np = problem.num_parameters();
  Eigen::VectorXd dJ = Eigen::VectorXd::Zero(np);  // Σ ∂Φ/∂p + Σ ∫ ∂H/∂p dt, physical
  const Eigen::VectorXd& p = problem.parameters();
  for (int e = 0; e <= N; ++e) {
    Eigen::VectorXd xm, xp;
    event_states(tr, e, &xm, &xp);
    EventEvaluation out;
    problem.event(e).evaluate(tr.event_times(e), xm, xp, p, DerivativeOrder::kFirst, 1.0, nullptr, &out);
    if (tr.nu[e].size() != out.psi.size()) return false;
    const Eigen::RowVectorXd dPhi = out.dphi + tr.nu[e].transpose() * out.dpsi;
    dJ += dPhi.tail(np).transpose();
  }
  for (int k = 0; k < N; ++k) {
    const PhaseModel& m = problem.phase(k);
    const PhaseTrajectory& ph = tr.phases[k];
    const int n = m.num_states(), nc = m.num_controls();
    Eigen::MatrixXd Hp(np, ph.t.size());
    for (Eigen::Index j = 0; j < ph.t.size(); ++j) {
      PhaseEvaluation e;
      m.evaluate(ph.t(j), ph.x.col(j), ph.u.col(j), p, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &e);
      Hp.col(j) = (e.dL.segment(n + nc + 1, np) + ph.lambda.col(j).transpose() * e.df.middleCols(n + nc + 1, np))
                      .transpose();
    }
    for (int i = 0; i < np; ++i) dJ(i) += integrate(ph.t, Hp.row(i).transpose());
  }
  *out = dJ;
  return true;
}

void check_parameters(const OcpProblem& problem, const OcpTrajectory& tr, const VerifyTolerances& tol,
                      Verification* v) {
  const std::vector<int> free = problem.free_parameters();
  if (free.empty()) return;
  const Eigen::VectorXd& p = problem.parameters();
  double b_worst = 0.0;
  std::string b_where = "every free parameter inside its bounds";
  std::vector<int> at_bound(free.size(), 0);  // −1 lower, +1 upper
  for (size_t j = 0; j < free.size(); ++j) {
    const ParameterSpec& s = problem.parameter(free[j]);
    const double lo = (s.lower - p(free[j])) / (1.0 + std::abs(s.lower));
    const double hi = (p(free[j]) - s.upper) / (1.0 + std::abs(s.upper));
    if (std::isfinite(s.lower) && lo > -tol.bound) at_bound[j] = -1;
    if (std::isfinite(s.upper) && hi > -tol.bound) at_bound[j] = 1;
    const double viol = std::max({0.0, std::isfinite(s.lower) ? lo : 0.0, std::isfinite(s.upper) ? hi : 0.0});
    if (viol > b_worst || std::isnan(p(free[j]))) {
      b_worst = std::isnan(p(free[j])) ? INFINITY : viol;
      b_where = problem.parameter_name(free[j]) + " = " + fmt("%.10g", p(free[j])) + " outside [" +
                fmt("%.10g", s.lower) + ", " + fmt("%.10g", s.upper) +
                "]: the bound is active at the optimum and this solution does not hold it (the indirect path "
                "treats parameters as unbounded: use the direct path, or fix the parameter at the bound)";
    }
  }
  add(v, "parameter_bounds", b_worst, tol.bound, b_where);
  // Stationarity, where the trajectory has costates and ν.
  bool have_H = true;
  for (const PhaseTrajectory& ph : tr.phases) have_H = have_H && finite_all(ph.H);
  Eigen::VectorXd dJ;
  if (!gradient_at(problem, tr, &dJ)) return;
  double worst = 0.0;
  std::string where;
  for (size_t j = 0; j < free.size(); ++j) {
    const double d = problem.parameter(free[j]).scale / problem.cost_scale() * dJ(free[j]);
    // At a lower bound J may only grow with p (d ≥ 0), at an upper one only fall.
    const double r = at_bound[j] < 0 ? std::max(0.0, -d) : at_bound[j] > 0 ? std::max(0.0, d) : std::abs(d);
    if (!(r <= worst)) {
      worst = std::isfinite(r) ? r : INFINITY;
      where = problem.parameter_name(free[j]) + (at_bound[j] ? " (at a bound)" : "");
    }
    if (where.empty()) where = problem.parameter_name(free[j]);
  }
  add(v, "parameter_stationarity", worst, have_H ? tol.parameter_stationarity : tol.parameter_stationarity_direct,
      "scaled dJ/dp = dPhi/dp + integral of dH/dp, largest for " + where +
          (have_H ? "" : " (direct costate estimates)"));
}

// The statement with the trajectory's values of the free parameters.
OcpProblem with_trajectory_parameters(const OcpProblem& problem, const OcpTrajectory& tr) {
  OcpProblem out = problem;
  if (tr.parameters.size() == problem.num_parameters())
    for (int i : problem.free_parameters()) out.set_parameter_value(i, tr.parameters(i));
  return out;
}

}  // namespace

bool VerifyTolerances::validate(std::string* why) const {
  const double values[] = {event_residual, hamiltonian_spread, transversality, path_constraint, bound,
                           resimulation,   resimulation_rtol,  resimulation_atol,
                           resimulated_path_constraint, parameter_stationarity, parameter_stationarity_direct};
  for (double t : values)
    if (!(std::isfinite(t) && t > 0)) {
      if (why) *why = "verification tolerances must be positive and finite";
      return false;
    }
  if (!std::isfinite(min_curvature)) {
    if (why) *why = "min_curvature must be finite";
    return false;
  }
  if (resimulation_points_per_phase < 2) {
    if (why) *why = "resimulation_points_per_phase must be at least 2";
    return false;
  }
  return true;
}

std::string Verification::failures() const {
  std::ostringstream s;
  for (const VerificationCheck& c : checks) {
    if (c.passed) continue;
    if (s.tellp() > 0) s << "; ";
    s << c.name << " " << c.value << (c.name == "legendre_clebsch" ? " <= " : " > ") << c.threshold
      << " (" << c.detail << ")";
  }
  return s.str();
}

const VerificationCheck* Verification::find(const std::string& name) const {
  for (const VerificationCheck& c : checks)
    if (c.name == name) return &c;
  return nullptr;
}

bool parameter_gradient(const OcpProblem& stated, const OcpTrajectory& trajectory, Eigen::VectorXd* dJ) {
  if (static_cast<int>(trajectory.phases.size()) != stated.num_phases() ||
      trajectory.event_times.size() != stated.num_events())
    return false;
  return gradient_at(with_trajectory_parameters(stated, trajectory), trajectory, dJ);
}

Verification verify(const OcpProblem& stated, const OcpTrajectory& trajectory,
                    const VerifyTolerances& tolerances) {
  Verification v;
  // The statement is validated as given; the checks evaluate it at the
  // trajectory's free-parameter values (which may lie outside their bounds:
  // parameter_bounds reports that).
  std::string why = stated.validate();
  const OcpProblem problem = with_trajectory_parameters(stated, trajectory);
  if (why.empty() && !tolerances.validate(&why)) why = "invalid tolerances: " + why;
  if (why.empty()) why = check_shape(problem, trajectory);
  if (why.empty() && !trajectory.ok) why = "the trajectory is not usable: " + trajectory.error;
  if (!why.empty()) {
    v.checks.push_back({"trajectory", INFINITY, 0.0, false, why});
    return v;
  }
  check_events(problem, trajectory, tolerances, &v);
  check_path_and_bounds(problem, trajectory, tolerances, &v);
  if (tolerances.check_hamiltonian) check_hamiltonian(problem, trajectory, tolerances, &v);
  if (tolerances.check_resimulation) check_resimulation(problem, trajectory, tolerances, &v);
  check_parameters(problem, trajectory, tolerances, &v);
  v.passed = std::all_of(v.checks.begin(), v.checks.end(), [](const VerificationCheck& c) { return c.passed; });
  return v;
}

void evaluate_along(const OcpProblem& stated, OcpTrajectory* tr) {
  // The trajectory's own values of the free parameters, where it has them.
  const OcpProblem problem = with_trajectory_parameters(stated, *tr);
  tr->parameters = problem.parameters();
  for (int k = 0; k < problem.num_phases() && k < static_cast<int>(tr->phases.size()); ++k) {
    const PhaseModel& m = problem.phase(k);
    PhaseTrajectory& p = tr->phases[k];
    const int ng = m.num_path_constraints();
    p.g.resize(ng, p.t.size());
    for (Eigen::Index j = 0; j < p.t.size() && ng > 0; ++j) {
      PhaseEvaluation e;
      m.evaluate(p.t(j), p.x.col(j), p.u.col(j), problem.parameters(), DerivativeOrder::kValue,
                 PhaseVariables::kAll, nullptr, &e);
      p.g.col(j) = e.g;
    }
  }
  // Physical ν from the scaled multipliers: ν = J ν̃ / C.
  if (static_cast<int>(tr->multipliers.size()) == problem.num_events()) {
    tr->nu.resize(problem.num_events());
    for (int e = 0; e < problem.num_events(); ++e)
      tr->nu[e] = problem.cost_scale() * tr->multipliers[e].cwiseQuotient(problem.constraint_scale(e));
  }
}

}  // namespace libopt
