#include "libopt/derivative_check.h"

#include <cmath>

namespace libopt {

void DerivativeCheck::update(double ad, double fd, const std::string& where) {
  ++entries;
  const double e = std::abs(ad - fd) / (1.0 + std::abs(fd));
  if (!(e <= max_error)) {  // also catches NaN
    max_error = std::isnan(e) ? INFINITY : e;
    worst = where + " (AD " + std::to_string(ad) + ", FD " + std::to_string(fd) + ")";
  }
}

namespace {

double step_for(double v, double step) { return step * (1.0 + std::abs(v)); }

}  // namespace

DerivativeCheck check_phase_derivatives(const PhaseModel& phase, double t,
                                        const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& p, const PhaseWeights& weights,
                                        double step) {
  const int n = phase.num_states(), m = phase.num_controls();
  const int np = static_cast<int>(p.size());
  const int nv = phase.num_variables(PhaseVariables::kAll, np);
  Eigen::VectorXd w(nv);
  w << x, u, t, p;
  auto split = [&](const Eigen::VectorXd& v, double& tt, Eigen::VectorXd& xx, Eigen::VectorXd& uu,
                   Eigen::VectorXd& pp) {
    xx = v.head(n);
    uu = v.segment(n, m);
    tt = v(n + m);
    pp = v.tail(np);
  };
  PhaseEvaluation ad;
  phase.evaluate(t, x, u, p, DerivativeOrder::kSecond, PhaseVariables::kAll, &weights, &ad);
  // Weighted gradient from the AD first derivatives.
  auto weighted_gradient = [&](const PhaseEvaluation& e) {
    Eigen::RowVectorXd g = weights.running_cost * e.dL;
    if (weights.dynamics.size()) g += weights.dynamics.transpose() * e.df;
    if (weights.path_constraints.size()) g += weights.path_constraints.transpose() * e.dg;
    return g;
  };
  DerivativeCheck check;
  for (int j = 0; j < nv; ++j) {
    const double h = step_for(w(j), step);
    Eigen::VectorXd wp = w, wm = w;
    wp(j) += h;
    wm(j) -= h;
    double tp, tm;
    Eigen::VectorXd xp, up, pp, xm, um, pm;
    split(wp, tp, xp, up, pp);
    split(wm, tm, xm, um, pm);
    PhaseEvaluation ep, em;
    phase.evaluate(tp, xp, up, pp, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &ep);
    phase.evaluate(tm, xm, um, pm, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &em);
    const std::string col = " wrt w[" + std::to_string(j) + "]";
    for (int i = 0; i < n; ++i)
      check.update(ad.df(i, j), (ep.f(i) - em.f(i)) / (2 * h), "df[" + std::to_string(i) + "]" + col);
    check.update(ad.dL(j), (ep.L - em.L) / (2 * h), "dL" + col);
    for (int i = 0; i < ad.g.size(); ++i)
      check.update(ad.dg(i, j), (ep.g(i) - em.g(i)) / (2 * h), "dg[" + std::to_string(i) + "]" + col);
    const Eigen::RowVectorXd dg = (weighted_gradient(ep) - weighted_gradient(em)) / (2 * h);
    for (int i = 0; i < nv; ++i)
      check.update(ad.hessian(i, j), dg(i), "hessian(" + std::to_string(i) + "," + std::to_string(j) + ")");
  }
  return check;
}

DerivativeCheck check_event_derivatives(const EventModel& event, double t,
                                        const Eigen::VectorXd& x_minus,
                                        const Eigen::VectorXd& x_plus, const Eigen::VectorXd& p,
                                        double cost_weight, const Eigen::VectorXd& nu,
                                        double step) {
  const int nm = static_cast<int>(x_minus.size()), npl = static_cast<int>(x_plus.size());
  const int np = static_cast<int>(p.size()), nv = 1 + nm + npl + np;
  Eigen::VectorXd v(nv);
  v << t, x_minus, x_plus, p;
  EventEvaluation ad;
  event.evaluate(t, x_minus, x_plus, p, DerivativeOrder::kSecond, cost_weight, &nu, &ad);
  auto eval = [&](const Eigen::VectorXd& vv, EventEvaluation& e) {
    event.evaluate(vv(0), vv.segment(1, nm), vv.segment(1 + nm, npl), vv.tail(np),
                   DerivativeOrder::kFirst, cost_weight, &nu, &e);
  };
  DerivativeCheck check;
  for (int j = 0; j < nv; ++j) {
    const double h = step_for(v(j), step);
    Eigen::VectorXd vp = v, vm = v;
    vp(j) += h;
    vm(j) -= h;
    EventEvaluation ep, em;
    eval(vp, ep);
    eval(vm, em);
    const std::string col = " wrt v[" + std::to_string(j) + "]";
    for (int i = 0; i < ad.psi.size(); ++i)
      check.update(ad.dpsi(i, j), (ep.psi(i) - em.psi(i)) / (2 * h), "dpsi[" + std::to_string(i) + "]" + col);
    check.update(ad.dphi(j), (ep.phi - em.phi) / (2 * h), "dphi" + col);
    const Eigen::RowVectorXd gp = cost_weight * ep.dphi + nu.transpose() * ep.dpsi;
    const Eigen::RowVectorXd gm = cost_weight * em.dphi + nu.transpose() * em.dpsi;
    for (int i = 0; i < nv; ++i)
      check.update(ad.hessian(i, j), (gp(i) - gm(i)) / (2 * h),
                   "hessian(" + std::to_string(i) + "," + std::to_string(j) + ")");
  }
  return check;
}

DerivativeCheck check_mpbvp_derivatives(const Mpbvp& problem, const MpbvpSolution& at, int stride,
                                        double step) {
  DerivativeCheck check;
  const Eigen::VectorXd& P = at.parameters;
  const int np = problem.num_parameters();
  std::string error;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    const auto& mesh = at.phases[k];
    for (Eigen::Index j = 0; j < mesh.tau.size(); j += std::max(1, stride)) {
      const double tau = mesh.tau(j);
      const Eigen::VectorXd y = mesh.y.col(j);
      Eigen::VectorXd F, Fp, Fm;
      Eigen::MatrixXd Jy, Jp;
      const std::string where = "phase " + std::to_string(k) + " node " + std::to_string(j);
      if (!problem.rhs(k, tau, y, P, F, &Jy, &Jp, &error)) {
        check.update(NAN, 0.0, where + ": " + error);
        continue;
      }
      for (int c = 0; c < d + np; ++c) {
        Eigen::VectorXd yp = y, ym = y, Pp = P, Pm = P;
        const double h = step_for(c < d ? y(c) : P(c - d), step);
        if (c < d) {
          yp(c) += h;
          ym(c) -= h;
        } else {
          Pp(c - d) += h;
          Pm(c - d) -= h;
        }
        if (!problem.rhs(k, tau, yp, Pp, Fp, nullptr, nullptr, &error) ||
            !problem.rhs(k, tau, ym, Pm, Fm, nullptr, nullptr, &error)) {
          check.update(NAN, 0.0, where + " (perturbed): " + error);
          continue;
        }
        const Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
        for (int i = 0; i < d; ++i) {
          const double a = c < d ? Jy(i, c) : Jp(i, c - d);
          check.update(a, fd(i), where + ": dF[" + std::to_string(i) + "]/d" +
                                     (c < d ? problem.component_name(k, c)
                                            : problem.parameter_name(c - d)));
        }
      }
    }
  }
  // Boundary Jacobian.
  const int N = problem.num_phases();
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  for (int k = 0; k < N; ++k) {
    ya[k] = at.phases[k].y.col(0);
    yb[k] = at.phases[k].y.col(at.phases[k].y.cols() - 1);
  }
  Eigen::VectorXd g, gp, gm;
  BoundaryJacobian J;
  if (!problem.boundary(ya, yb, P, g, &J, &error)) {
    check.update(NAN, 0.0, "boundary: " + error);
    return check;
  }
  for (int k = 0; k < N; ++k) {
    for (int end = 0; end < 2; ++end) {
      std::vector<Eigen::VectorXd>& side = end ? yb : ya;
      const Eigen::MatrixXd& block = end ? J.d_end[k] : J.d_start[k];
      for (int c = 0; c < problem.dimension(k); ++c) {
        const double v = side[k](c), h = step_for(v, step);
        side[k](c) = v + h;
        const bool okp = problem.boundary(ya, yb, P, gp, nullptr, &error);
        side[k](c) = v - h;
        const bool okm = problem.boundary(ya, yb, P, gm, nullptr, &error);
        side[k](c) = v;
        if (!okp || !okm) {
          check.update(NAN, 0.0, "boundary (perturbed): " + error);
          continue;
        }
        for (Eigen::Index i = 0; i < g.size(); ++i)
          check.update(block(i, c), (gp(i) - gm(i)) / (2 * h),
                       "d(" + problem.residual_name(static_cast<int>(i)) + ")/d " +
                           problem.component_name(k, c) + (end ? " at end" : " at start") +
                           " of phase " + std::to_string(k));
      }
    }
  }
  for (int c = 0; c < np; ++c) {
    Eigen::VectorXd Pp = P, Pm = P;
    const double h = step_for(P(c), step);
    Pp(c) += h;
    Pm(c) -= h;
    if (!problem.boundary(ya, yb, Pp, gp, nullptr, &error) ||
        !problem.boundary(ya, yb, Pm, gm, nullptr, &error)) {
      check.update(NAN, 0.0, "boundary (perturbed): " + error);
      continue;
    }
    for (Eigen::Index i = 0; i < g.size(); ++i)
      check.update(J.d_parameters(i, c), (gp(i) - gm(i)) / (2 * h),
                   "d(" + problem.residual_name(static_cast<int>(i)) + ")/d " +
                       problem.parameter_name(c));
  }
  return check;
}

}  // namespace libopt
