// Generation of the MPBVP of the minimum principle (see indirect.h).
#include "libopt/indirect.h"

#include <array>

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace libopt {

IndirectMpbvp::IndirectMpbvp(OcpProblem statement, IndirectOptions options)
    : problem_(std::move(statement)), options_(options) {
  const OcpProblem& problem = problem_;
  const std::string why = problem.validate();
  if (!why.empty()) throw std::invalid_argument("invalid problem: " + why);
  // The control solve and costate equations use fixed-size workspaces.
  for (int k = 0; k < problem.num_phases(); ++k) {
    const PhaseModel& m = problem.phase(k);
    const int nv = m.num_variables(PhaseVariables::kAll, problem.num_parameters());
    if (m.num_states() > kMaxPhaseVariables || m.num_controls() > kMaxPhaseVariables ||
        m.num_path_constraints() > kMaxPhaseVariables || nv > kMaxPhaseVariables)
      throw std::invalid_argument(
          "invalid problem: phase " + std::to_string(k) + " has states + controls + 1 + parameters = " +
          std::to_string(nv) + "; the indirect path holds at most " +
          std::to_string(kMaxPhaseVariables) + " (solve_direct has no limit)");
  }
  for (int k = 0; k < problem.num_phases(); ++k) phases_.emplace_back(problem, k);
  for (int e = 0; e < problem.num_events(); ++e) events_.emplace_back(problem, e);
  // Linkage dimensions must match the phases they join.
  const int N = problem.num_phases();
  time_index_.assign(N + 1, -1);
  nu_offset_.assign(N + 1, 0);
  int np = 0;
  for (int e = 0; e <= N; ++e)
    if (problem.event_time(e).free) time_index_[e] = np++;
  for (int e = 0; e <= N; ++e) {
    nu_offset_[e] = np;
    np += events_[e].num_constraints();
  }
  num_parameters_ = np;
  // Residual rows, in the order boundary() writes them.
  for (int e = 0; e <= N; ++e) {
    const std::string name = problem.event_name(e);
    for (int i = 0; i < events_[e].num_constraints(); ++i)
      rows_.push_back({e, name + ": constraint psi[" + std::to_string(i) + "]"});
    if (e > 0)
      for (int i = 0; i < problem.num_states(e - 1); ++i)
        rows_.push_back({e, name + ": lambda-(" + problem.state_name(e - 1, i) + ") = dPhi/dx-"});
    if (e < N)
      for (int i = 0; i < problem.num_states(e); ++i)
        rows_.push_back({e, name + ": lambda+(" + problem.state_name(e, i) + ") = -dPhi/dx+"});
    if (time_index_[e] >= 0) rows_.push_back({e, name + ": Hamiltonian condition (free time)"});
  }
  if (static_cast<int>(rows_.size()) != num_boundary_conditions()) {
    throw std::invalid_argument(
        "invalid problem: the boundary conditions (" + std::to_string(rows_.size()) +
        ") do not match the unknowns (" + std::to_string(num_boundary_conditions()) +
        "); an event's constraints must not exceed the states it constrains");
  }
}

double IndirectMpbvp::scaled_event_time(int event, const Eigen::VectorXd& P) const {
  const int i = time_index_[event];
  return i >= 0 ? P(i) : problem_.event_time(event).value / problem_.time_scale();
}

bool IndirectMpbvp::rhs(int k, double tau, const Eigen::Ref<const Eigen::VectorXd>& y,
                        const Eigen::VectorXd& P, Eigen::VectorXd& F, Eigen::MatrixXd* dF_dy,
                        Eigen::MatrixXd* dF_dp, std::string* error) const {
  // The hot path of every back-end: small matrices have a fixed maximum
  // size (stack) and the phase evaluation is per-thread scratch, so a call
  // allocates only what the control solution returns.
  using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPhaseVariables,
                                 kMaxPhaseVariables>;
  const ScaledPhase& sp = phases_[k];
  const int n = sp.num_states(), m = sp.num_controls();
  const double ta = scaled_event_time(k, P), tb = scaled_event_time(k + 1, P);
  const double dt = tb - ta, t = ta + tau * dt;
  thread_local Eigen::VectorXd x, lambda;
  x = y.head(n);
  lambda = y.tail(n);

  const ControlSolution c = solve_control(k, t, x, lambda);
  if (!c.ok) {
    if (error) *error = "phase " + std::to_string(k) + " at tau=" + std::to_string(tau) + ": " + c.error;
    return false;
  }
  const bool derivatives = dF_dy || dF_dp;
  thread_local PhaseWeights weights;
  weights.running_cost = 1.0;
  weights.dynamics = lambda;
  thread_local PhaseEvaluation e;
  sp.evaluate(t, x, c.u, derivatives ? DerivativeOrder::kSecond : DerivativeOrder::kFirst,
              PhaseVariables::kAll, &weights, &e);
  if (!e.finite) {
    if (error) *error = "phase " + std::to_string(k) + " at tau=" + std::to_string(tau) +
                        ": dynamics or running cost returned NaN/Inf";
    return false;
  }
  // Columns of w: x [0, n), u [n, n+m), t [n+m], p. H_x = L_x + λᵀ f_x.
  Vec<double> Hx(n);
  for (int j = 0; j < n; ++j) {
    double v = e.dL(j);
    for (int i = 0; i < n; ++i) v += lambda(i) * e.df(i, j);
    Hx(j) = v;
  }
  F.resize(2 * n);
  F.head(n) = dt * e.f;
  F.tail(n) = -dt * Hx;
  if (!derivatives) return true;

  const Eigen::MatrixXd& S = e.hessian;  // ∂²H̃/∂w²
  const auto fx = e.df.leftCols(n);
  const auto fu = e.df.middleCols(n, m);
  const auto ft = e.df.col(n + m);
  // du*/dz for z = (x, λ, t): −H_uu⁻¹ [H_ux, f_uᵀ, H_ut] on free controls.
  SmallMat Ux = SmallMat::Zero(m, n), Ul = SmallMat::Zero(m, n);
  Vec<double> Ut = Vec<double>::Zero(m);
  std::array<int, kMaxPhaseVariables> free{};
  int nf = 0;
  for (int i = 0; i < m; ++i)
    if (!c.at_bound[i]) free[nf++] = i;
  if (nf > 0) {
    SmallMat Huu(nf, nf);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPhaseVariables,
                  2 * kMaxPhaseVariables + 1>
        rhs_mat(nf, 2 * n + 1);
    for (int a = 0; a < nf; ++a) {
      const int ia = n + free[a];
      for (int b = 0; b < nf; ++b) Huu(a, b) = S(ia, n + free[b]);
      rhs_mat.block(a, 0, 1, n) = S.block(ia, 0, 1, n);
      rhs_mat.block(a, n, 1, n) = fu.col(free[a]).transpose();
      rhs_mat(a, 2 * n) = S(ia, n + m);
    }
    const Eigen::LLT<SmallMat> llt(Huu);
    const decltype(rhs_mat) sol = -llt.solve(rhs_mat);
    for (int a = 0; a < nf; ++a) {
      Ux.row(free[a]) = sol.block(a, 0, 1, n);
      Ul.row(free[a]) = sol.block(a, n, 1, n);
      Ut(free[a]) = sol(a, 2 * n);
    }
  }
  const auto Sxx = S.topLeftCorner(n, n);
  const auto Sxu = S.block(0, n, n, m);
  const auto Sxt = S.block(0, n + m, n, 1);
  if (dF_dy) {
    dF_dy->resize(2 * n, 2 * n);
    dF_dy->topLeftCorner(n, n).noalias() = dt * fx;
    dF_dy->topLeftCorner(n, n).noalias() += dt * (fu * Ux);
    dF_dy->topRightCorner(n, n).noalias() = dt * (fu * Ul);
    dF_dy->bottomLeftCorner(n, n).noalias() = -dt * Sxx;
    dF_dy->bottomLeftCorner(n, n).noalias() -= dt * (Sxu * Ux);
    dF_dy->bottomRightCorner(n, n).noalias() = -dt * fx.transpose();
    dF_dy->bottomRightCorner(n, n).noalias() -= dt * (Sxu * Ul);
  }
  if (dF_dp) {
    dF_dp->setZero(2 * n, num_parameters_);
    // G = F/dt and its total time derivative G_t.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxPhaseVariables, 1> G(2 * n), Gt(2 * n);
    G.head(n) = e.f;
    G.tail(n) = -Hx;
    Gt.head(n) = ft + fu * Ut;
    Gt.tail(n) = -(Sxt + Sxu * Ut);
    if (time_index_[k] >= 0) dF_dp->col(time_index_[k]) += -G + dt * (1.0 - tau) * Gt;
    if (time_index_[k + 1] >= 0) dF_dp->col(time_index_[k + 1]) += G + dt * tau * Gt;
  }
  return true;
}

bool IndirectMpbvp::hamiltonian_at(int k, double t, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& lambda, double* H,
                                   Eigen::RowVectorXd* dH_dx, Eigen::VectorXd* f, double* dH_dt,
                                   std::string* error) const {
  const ScaledPhase& sp = phases_[k];
  const int n = sp.num_states(), m = sp.num_controls();
  const ControlSolution c = solve_control(k, t, x, lambda);
  if (!c.ok) {
    if (error) *error = "phase " + std::to_string(k) + " at its end: " + c.error;
    return false;
  }
  PhaseEvaluation e;
  sp.evaluate(t, x, c.u, DerivativeOrder::kFirst, PhaseVariables::kAll, nullptr, &e);
  if (!e.finite) {
    if (error) *error = "phase " + std::to_string(k) + ": NaN/Inf at its end";
    return false;
  }
  const Eigen::RowVectorXd Hw = e.dL + lambda.transpose() * e.df;
  // Envelope theorem: with H_u = 0 (or u at a bound, du = 0) the total
  // derivatives of H* are the partial ones.
  *H = e.L + lambda.dot(e.f);
  *dH_dx = Hw.head(n);
  *f = e.f;
  *dH_dt = Hw(n + m);
  return true;
}

bool IndirectMpbvp::boundary(const std::vector<Eigen::VectorXd>& ya,
                             const std::vector<Eigen::VectorXd>& yb, const Eigen::VectorXd& P,
                             Eigen::VectorXd& g, BoundaryJacobian* J,
                             std::string* error) const {
  const int N = problem_.num_phases();
  g.resize(num_boundary_conditions());
  if (J) {
    J->d_start.resize(N);
    J->d_end.resize(N);
    for (int k = 0; k < N; ++k) {
      J->d_start[k].setZero(g.size(), dimension(k));
      J->d_end[k].setZero(g.size(), dimension(k));
    }
    J->d_parameters.setZero(g.size(), num_parameters_);
  }
  int row = 0;
  for (int e = 0; e <= N; ++e) {
    const ScaledEvent& ev = events_[e];
    const int nm = ev.num_minus(), npl = ev.num_plus(), nc = ev.num_constraints();
    const double t = scaled_event_time(e, P);
    const int ti = time_index_[e];
    const Eigen::VectorXd xm = e > 0 ? Eigen::VectorXd(yb[e - 1].head(nm)) : Eigen::VectorXd();
    const Eigen::VectorXd lm = e > 0 ? Eigen::VectorXd(yb[e - 1].tail(nm)) : Eigen::VectorXd();
    const Eigen::VectorXd xp = e < N ? Eigen::VectorXd(ya[e].head(npl)) : Eigen::VectorXd();
    const Eigen::VectorXd lp = e < N ? Eigen::VectorXd(ya[e].tail(npl)) : Eigen::VectorXd();
    const Eigen::VectorXd nu = P.segment(nu_offset_[e], nc);
    EventEvaluation ee;
    ev.evaluate(t, xm, xp, DerivativeOrder::kSecond, 1.0, &nu, &ee);
    if (!ee.finite) {
      if (error) *error = "event " + std::to_string(e) + " (" + problem_.event_name(e) +
                          "): constraints or cost returned NaN/Inf";
      return false;
    }
    // Columns of v: t [0], x⁻ [1, 1+nm), x⁺ [1+nm, 1+nm+npl).
    const int cm = 1, cp = 1 + nm;
    const Eigen::RowVectorXd dPhi = ee.dphi + nu.transpose() * ee.dpsi;
    const Eigen::MatrixXd& S = ee.hessian;
    // ψ̃ = 0
    g.segment(row, nc) = ee.psi;
    if (J) {
      if (e > 0) J->d_end[e - 1].block(row, 0, nc, nm) = ee.dpsi.middleCols(cm, nm);
      if (e < N) J->d_start[e].block(row, 0, nc, npl) = ee.dpsi.middleCols(cp, npl);
      if (ti >= 0) J->d_parameters.block(row, ti, nc, 1) = ee.dpsi.col(0);
    }
    row += nc;
    // λ⁻ − ∂Φ/∂x⁻ = 0
    if (e > 0) {
      g.segment(row, nm) = lm - dPhi.segment(cm, nm).transpose();
      if (J) {
        J->d_end[e - 1].block(row, nm, nm, nm).setIdentity();
        J->d_end[e - 1].block(row, 0, nm, nm) -= S.block(cm, cm, nm, nm);
        if (e < N) J->d_start[e].block(row, 0, nm, npl) -= S.block(cm, cp, nm, npl);
        if (ti >= 0) J->d_parameters.block(row, ti, nm, 1) -= S.block(cm, 0, nm, 1);
        J->d_parameters.block(row, nu_offset_[e], nm, nc) -= ee.dpsi.middleCols(cm, nm).transpose();
      }
      row += nm;
    }
    // λ⁺ + ∂Φ/∂x⁺ = 0
    if (e < N) {
      g.segment(row, npl) = lp + dPhi.segment(cp, npl).transpose();
      if (J) {
        J->d_start[e].block(row, npl, npl, npl).setIdentity();
        J->d_start[e].block(row, 0, npl, npl) += S.block(cp, cp, npl, npl);
        if (e > 0) J->d_end[e - 1].block(row, 0, npl, nm) += S.block(cp, cm, npl, nm);
        if (ti >= 0) J->d_parameters.block(row, ti, npl, 1) += S.block(cp, 0, npl, 1);
        J->d_parameters.block(row, nu_offset_[e], npl, nc) += ee.dpsi.middleCols(cp, npl).transpose();
      }
      row += npl;
    }
    // H⁻ − H⁺ + ∂Φ/∂t = 0 at a free time.
    if (ti >= 0) {
      double value = dPhi(0);
      if (J) {
        J->d_parameters(row, ti) += S(0, 0);
        if (e > 0) J->d_end[e - 1].block(row, 0, 1, nm) += S.block(0, cm, 1, nm);
        if (e < N) J->d_start[e].block(row, 0, 1, npl) += S.block(0, cp, 1, npl);
        J->d_parameters.block(row, nu_offset_[e], 1, nc) += ee.dpsi.col(0).transpose();
      }
      double H, Ht;
      Eigen::RowVectorXd Hx;
      Eigen::VectorXd f;
      if (e > 0) {
        if (!hamiltonian_at(e - 1, t, xm, lm, &H, &Hx, &f, &Ht, error)) return false;
        value += H;
        if (J) {
          J->d_end[e - 1].block(row, 0, 1, nm) += Hx;
          J->d_end[e - 1].block(row, nm, 1, nm) += f.transpose();
          J->d_parameters(row, ti) += Ht;
        }
      }
      if (e < N) {
        if (!hamiltonian_at(e, t, xp, lp, &H, &Hx, &f, &Ht, error)) return false;
        value -= H;
        if (J) {
          J->d_start[e].block(row, 0, 1, npl) -= Hx;
          J->d_start[e].block(row, npl, 1, npl) -= f.transpose();
          J->d_parameters(row, ti) -= Ht;
        }
      }
      g(row) = value;
      ++row;
    }
  }
  return true;
}

std::string IndirectMpbvp::residual_name(int row) const {
  return (row >= 0 && row < static_cast<int>(rows_.size())) ? rows_[row].what : Mpbvp::residual_name(row);
}

std::string IndirectMpbvp::parameter_name(int index) const {
  for (int e = 0; e < problem_.num_events(); ++e)
    if (time_index_[e] == index) return "time of " + problem_.event_name(e);
  for (int e = problem_.num_events() - 1; e >= 0; --e)
    if (index >= nu_offset_[e])
      return "nu[" + std::to_string(index - nu_offset_[e]) + "] of " + problem_.event_name(e);
  return Mpbvp::parameter_name(index);
}

std::string IndirectMpbvp::component_name(int phase, int i) const {
  const int n = problem_.num_states(phase);
  return i < n ? problem_.state_name(phase, i) : "lambda_" + problem_.state_name(phase, i - n);
}

}  // namespace libopt
