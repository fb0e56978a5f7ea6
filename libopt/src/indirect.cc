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
  if (!options_.control_laws.empty()) {
    if (static_cast<int>(options_.control_laws.size()) != problem.num_phases())
      throw std::invalid_argument("invalid options: control_laws must have one entry per phase (null: minimum of H)");
    for (const auto& law : options_.control_laws)
      if (law && !problem.free_parameters().empty())
        throw std::invalid_argument(
            "invalid options: control laws (multi-arc formulations) cannot be combined with free static "
            "parameters; fix the parameters or solve the direct path");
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
  free_ = problem.free_parameters();
  param_offset_ = np;
  np += static_cast<int>(free_.size());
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
    for (int j : free_)
      rows_.push_back({e, name + ": lambda_p-(" + problem.parameter_name(j) + ") - lambda_p+ = dPhi/dp"});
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

Eigen::VectorXd IndirectMpbvp::parameters(const Eigen::VectorXd& P) const {
  if (free_.empty()) return problem_.parameters();
  return parameters_with_free(problem_, P.segment(param_offset_, num_free_parameters()));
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
  const int q = num_free_parameters();
  thread_local Eigen::VectorXd x, lambda, p;
  x = y.head(n);
  lambda = y.tail(n);
  // The control solve and every evaluation below see the iterate's p.
  if (q > 0) p = parameters(P);
  const ParameterOverride guard(q > 0 ? &p : nullptr);
  // Column of free parameter j in w = (x, u, t, p).
  auto pc = [&](int j) { return n + m + 1 + free_[j]; };

  const bool derivatives = dF_dy || dF_dp;
  // A prescribed control law (multi-arc arcs) brings its own derivatives.
  const ControlLaw* law = control_law(k);
  thread_local Eigen::MatrixXd du_law;
  const ControlSolution c = law ? law_control(k, t, x, lambda, derivatives ? &du_law : nullptr)
                                : solve_control(k, t, x, lambda);
  if (!c.ok) {
    if (error) *error = "phase " + std::to_string(k) + " at tau=" + std::to_string(tau) + ": " + c.error;
    return false;
  }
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
  // H_p̃ = L_p̃ + λᵀ f_p̃ of the free parameters.
  Eigen::RowVectorXd Hp(q);
  for (int j = 0; j < q; ++j) Hp(j) = e.dL(pc(j)) + lambda.dot(e.df.col(pc(j)));
  F.resize(2 * n + q);
  F.head(n) = dt * e.f;
  F.segment(n, q) = -dt * Hp.transpose();
  F.tail(n) = -dt * Hx;
  if (!derivatives) return true;

  const Eigen::MatrixXd& S = e.hessian;  // ∂²H̃/∂w²
  const auto fx = e.df.leftCols(n);
  const auto fu = e.df.middleCols(n, m);
  const auto ft = e.df.col(n + m);
  // du*/dz for z = (x, λ, t): −H_uu⁻¹ [H_ux, f_uᵀ, H_ut] on free controls.
  SmallMat Ux = SmallMat::Zero(m, n), Ul = SmallMat::Zero(m, n);
  Vec<double> Ut = Vec<double>::Zero(m);
  Eigen::MatrixXd Up = Eigen::MatrixXd::Zero(m, q);  // du*/dp̃
  std::array<int, kMaxPhaseVariables> free{};
  int nf = 0;
  for (int i = 0; i < m; ++i)
    if (!c.at_bound[i]) free[nf++] = i;
  if (c.tangent.size()) {
    // Unit-norm groups: du* = −Z R⁻¹ Zᵀ H̃_uz (see ControlSolution::tangent).
    Eigen::MatrixXd Huz(m, 2 * n + 1 + q);
    for (int i = 0; i < m; ++i) {
      Huz.block(i, 0, 1, n) = S.block(n + i, 0, 1, n);
      Huz.block(i, n, 1, n) = fu.col(i).transpose();
      Huz(i, 2 * n) = S(n + i, n + m);
      for (int j = 0; j < q; ++j) Huz(i, 2 * n + 1 + j) = S(n + i, pc(j));
    }
    const Eigen::MatrixXd sol =
        -c.tangent * c.reduced_hessian.llt().solve(c.tangent.transpose() * Huz);
    Ux = sol.leftCols(n);
    Ul = sol.middleCols(n, n);
    Ut = sol.col(2 * n);
    Up = sol.rightCols(q);
  } else if (nf > 0) {
    SmallMat Huu(nf, nf);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPhaseVariables,
                  3 * kMaxPhaseVariables + 1>
        rhs_mat(nf, 2 * n + 1 + q);
    for (int a = 0; a < nf; ++a) {
      const int ia = n + free[a];
      for (int b = 0; b < nf; ++b) Huu(a, b) = S(ia, n + free[b]);
      rhs_mat.block(a, 0, 1, n) = S.block(ia, 0, 1, n);
      rhs_mat.block(a, n, 1, n) = fu.col(free[a]).transpose();
      rhs_mat(a, 2 * n) = S(ia, n + m);
      for (int j = 0; j < q; ++j) rhs_mat(a, 2 * n + 1 + j) = S(ia, pc(j));
    }
    const Eigen::LLT<SmallMat> llt(Huu);
    const decltype(rhs_mat) sol = -llt.solve(rhs_mat);
    for (int a = 0; a < nf; ++a) {
      Ux.row(free[a]) = sol.block(a, 0, 1, n);
      Ul.row(free[a]) = sol.block(a, n, 1, n);
      Ut(free[a]) = sol(a, 2 * n);
      for (int j = 0; j < q; ++j) Up(free[a], j) = sol(a, 2 * n + 1 + j);
    }
  }
  if (law) {
    Ux = du_law.leftCols(n);
    Ul = du_law.middleCols(n, n);
    Ut = du_law.col(2 * n);
  }
  const auto Sxx = S.topLeftCorner(n, n);
  const auto Sxu = S.block(0, n, n, m);
  const auto Sxt = S.block(0, n + m, n, 1);
  // Rows of S at the free parameters: S_px, S_pu, S_pt, S_pp (q × ...).
  Eigen::MatrixXd Spx(q, n), Spu(q, m), Spp(q, q), fp(n, q), Sxp(n, q);
  Eigen::VectorXd Spt(q);
  for (int j = 0; j < q; ++j) {
    Spx.row(j) = S.block(pc(j), 0, 1, n);
    Spu.row(j) = S.block(pc(j), n, 1, m);
    Spt(j) = S(pc(j), n + m);
    for (int i = 0; i < q; ++i) Spp(j, i) = S(pc(j), pc(i));
    fp.col(j) = e.df.col(pc(j));
    Sxp.col(j) = S.block(0, pc(j), n, 1);
  }
  if (dF_dy) {
    // y = (x̃ [0, n), λ̃_p [n, n+q), λ̃ [n+q, 2n+q)); nothing depends on λ̃_p.
    const int l0 = n + q;
    dF_dy->setZero(2 * n + q, 2 * n + q);
    dF_dy->topLeftCorner(n, n).noalias() = dt * fx;
    dF_dy->topLeftCorner(n, n).noalias() += dt * (fu * Ux);
    dF_dy->block(0, l0, n, n).noalias() = dt * (fu * Ul);
    dF_dy->block(l0, 0, n, n).noalias() = -dt * Sxx;
    dF_dy->block(l0, 0, n, n).noalias() -= dt * (Sxu * Ux);
    dF_dy->block(l0, l0, n, n).noalias() = -dt * fx.transpose();
    dF_dy->block(l0, l0, n, n).noalias() -= dt * (Sxu * Ul);
    if (q > 0) {
      dF_dy->block(n, 0, q, n) = -dt * (Spx + Spu * Ux);
      dF_dy->block(n, l0, q, n) = -dt * (fp.transpose() + Spu * Ul);
    }
  }
  if (dF_dp) {
    dF_dp->setZero(2 * n + q, num_parameters_);
    // G = F/dt and its total time derivative G_t.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * kMaxPhaseVariables, 1> G(2 * n + q), Gt(2 * n + q);
    G.head(n) = e.f;
    G.segment(n, q) = -Hp.transpose();
    G.tail(n) = -Hx;
    Gt.head(n) = ft + fu * Ut;
    Gt.segment(n, q) = -(Spt + Spu * Ut);
    Gt.tail(n) = -(Sxt + Sxu * Ut);
    if (time_index_[k] >= 0) dF_dp->col(time_index_[k]) += -G + dt * (1.0 - tau) * Gt;
    if (time_index_[k + 1] >= 0) dF_dp->col(time_index_[k + 1]) += G + dt * tau * Gt;
    // The free parameters (total derivatives through u*).
    for (int j = 0; j < q; ++j) {
      const int c = param_offset_ + j;
      dF_dp->block(0, c, n, 1) = dt * (fp.col(j) + fu * Up.col(j));
      dF_dp->block(n, c, q, 1) = -dt * (Spp.col(j) + Spu * Up.col(j));
      dF_dp->block(n + q, c, n, 1) = -dt * (Sxp.col(j) + Sxu * Up.col(j));
    }
  }
  return true;
}

bool IndirectMpbvp::hamiltonian_at(int k, double t, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& lambda, double* H,
                                   Eigen::RowVectorXd* dH_dx, Eigen::VectorXd* f, double* dH_dt,
                                   Eigen::RowVectorXd* dH_dp, std::string* error) const {
  const ScaledPhase& sp = phases_[k];
  const int n = sp.num_states(), m = sp.num_controls();
  const ControlLaw* law = control_law(k);
  Eigen::MatrixXd du;
  const ControlSolution c = law ? law_control(k, t, x, lambda, &du) : solve_control(k, t, x, lambda);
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
  if (law) {
    // No envelope theorem for a prescribed control: dH = H_z + H_u du/dz
    // (H_u = 0 on a singular arc at the solution; not at the iterates).
    const Eigen::RowVectorXd Hu = Hw.segment(n, m);
    *dH_dx += Hu * du.leftCols(n);
    *f += (Hu * du.middleCols(n, n)).transpose();
    *dH_dt += Hu.dot(du.col(2 * n));
  }
  dH_dp->resize(num_free_parameters());
  for (int j = 0; j < num_free_parameters(); ++j) (*dH_dp)(j) = Hw(n + m + 1 + free_[j]);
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
  const int q = num_free_parameters(), pq = param_offset_;
  const Eigen::VectorXd p = parameters(P);
  const ParameterOverride guard(q > 0 ? &p : nullptr);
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
    // λ̃ follows λ̃_p in y (see the top of indirect.h): its column offset.
    const int lcm = nm + q, lcp = npl + q;
    EventEvaluation ee;
    ev.evaluate(t, xm, xp, DerivativeOrder::kSecond, 1.0, &nu, &ee);
    if (!ee.finite) {
      if (error) *error = "event " + std::to_string(e) + " (" + problem_.event_name(e) +
                          "): constraints or cost returned NaN/Inf";
      return false;
    }
    // Columns of v: t [0], x⁻ [1, 1+nm), x⁺ [1+nm, 1+nm+npl), p; free
    // parameter j at pv(j).
    const int cm = 1, cp = 1 + nm;
    auto pv = [&](int j) { return 1 + nm + npl + free_[j]; };
    // Writes the p̃ columns of rows [r, r+len) from rows [a, a+len) of M (sign s).
    auto p_columns = [&](int r, int len, const Eigen::MatrixXd& M, int a, double sgn) {
      for (int j = 0; j < q; ++j) J->d_parameters.block(r, pq + j, len, 1) += sgn * M.block(a, pv(j), len, 1);
    };
    const Eigen::RowVectorXd dPhi = ee.dphi + nu.transpose() * ee.dpsi;
    const Eigen::MatrixXd& S = ee.hessian;
    // ψ̃ = 0
    g.segment(row, nc) = ee.psi;
    if (J) {
      if (e > 0) J->d_end[e - 1].block(row, 0, nc, nm) = ee.dpsi.middleCols(cm, nm);
      if (e < N) J->d_start[e].block(row, 0, nc, npl) = ee.dpsi.middleCols(cp, npl);
      if (ti >= 0) J->d_parameters.block(row, ti, nc, 1) = ee.dpsi.col(0);
      p_columns(row, nc, ee.dpsi, 0, 1.0);
    }
    row += nc;
    // λ⁻ − ∂Φ/∂x⁻ = 0
    if (e > 0) {
      g.segment(row, nm) = lm - dPhi.segment(cm, nm).transpose();
      if (J) {
        J->d_end[e - 1].block(row, lcm, nm, nm).setIdentity();
        J->d_end[e - 1].block(row, 0, nm, nm) -= S.block(cm, cm, nm, nm);
        if (e < N) J->d_start[e].block(row, 0, nm, npl) -= S.block(cm, cp, nm, npl);
        if (ti >= 0) J->d_parameters.block(row, ti, nm, 1) -= S.block(cm, 0, nm, 1);
        J->d_parameters.block(row, nu_offset_[e], nm, nc) -= ee.dpsi.middleCols(cm, nm).transpose();
        p_columns(row, nm, S, cm, -1.0);
      }
      row += nm;
    }
    // λ⁺ + ∂Φ/∂x⁺ = 0
    if (e < N) {
      g.segment(row, npl) = lp + dPhi.segment(cp, npl).transpose();
      if (J) {
        J->d_start[e].block(row, lcp, npl, npl).setIdentity();
        J->d_start[e].block(row, 0, npl, npl) += S.block(cp, cp, npl, npl);
        if (e > 0) J->d_end[e - 1].block(row, 0, npl, nm) += S.block(cp, cm, npl, nm);
        if (ti >= 0) J->d_parameters.block(row, ti, npl, 1) += S.block(cp, 0, npl, 1);
        J->d_parameters.block(row, nu_offset_[e], npl, nc) += ee.dpsi.middleCols(cp, npl).transpose();
        p_columns(row, npl, S, cp, 1.0);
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
        p_columns(row, 1, S, 0, 1.0);
      }
      double H, Ht;
      Eigen::RowVectorXd Hx, Hp;
      Eigen::VectorXd f;
      if (e > 0) {
        if (!hamiltonian_at(e - 1, t, xm, lm, &H, &Hx, &f, &Ht, &Hp, error)) return false;
        value += H;
        if (J) {
          J->d_end[e - 1].block(row, 0, 1, nm) += Hx;
          J->d_end[e - 1].block(row, lcm, 1, nm) += f.transpose();
          J->d_parameters(row, ti) += Ht;
          J->d_parameters.block(row, pq, 1, q) += Hp;
        }
      }
      if (e < N) {
        if (!hamiltonian_at(e, t, xp, lp, &H, &Hx, &f, &Ht, &Hp, error)) return false;
        value -= H;
        if (J) {
          J->d_start[e].block(row, 0, 1, npl) -= Hx;
          J->d_start[e].block(row, lcp, 1, npl) -= f.transpose();
          J->d_parameters(row, ti) -= Ht;
          J->d_parameters.block(row, pq, 1, q) -= Hp;
        }
      }
      g(row) = value;
      ++row;
    }
    // λ̃_p⁻ − λ̃_p⁺ − ∂Φ/∂p̃ = 0 (λ̃_p⁻ = 0 at the start, λ̃_p⁺ = 0 at the end).
    if (q > 0) {
      for (int j = 0; j < q; ++j) {
        double value = -dPhi(pv(j));
        if (e > 0) value += yb[e - 1](nm + j);
        if (e < N) value -= ya[e](npl + j);
        g(row + j) = value;
      }
      if (J) {
        if (e > 0) J->d_end[e - 1].block(row, nm, q, q).setIdentity();
        if (e < N) J->d_start[e].block(row, npl, q, q) -= Eigen::MatrixXd::Identity(q, q);
        for (int j = 0; j < q; ++j) {
          const int r = row + j, a = pv(j);
          if (e > 0) J->d_end[e - 1].block(r, 0, 1, nm) -= S.block(a, cm, 1, nm);
          if (e < N) J->d_start[e].block(r, 0, 1, npl) -= S.block(a, cp, 1, npl);
          if (ti >= 0) J->d_parameters(r, ti) -= S(a, 0);
          J->d_parameters.block(r, nu_offset_[e], 1, nc) -= ee.dpsi.col(a).transpose();
          for (int i = 0; i < q; ++i) J->d_parameters(r, pq + i) -= S(a, pv(i));
        }
      }
      row += q;
    }
  }
  return true;
}

const ControlLaw* IndirectMpbvp::control_law(int phase) const {
  return options_.control_laws.empty() ? nullptr : options_.control_laws[phase].get();
}

ControlSolution IndirectMpbvp::law_control(int phase, double t, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& lambda, Eigen::MatrixXd* du) const {
  const ScaledPhase& sp = phases_[phase];
  const int m = sp.num_controls();
  ControlSolution out;
  std::string why;
  if (!control_law(phase)->evaluate(t, x, lambda, out.u, du, &why)) {
    out.status = ControlStatus::kNotConverged;
    out.error = control_law(phase)->name() + " control: " + why;
    if (out.u.size() != m) out.u = Eigen::VectorXd::Zero(m);
    return out;
  }
  PhaseEvaluation e;
  sp.evaluate(t, x, out.u, DerivativeOrder::kValue, PhaseVariables::kAll, nullptr, &e);
  if (!e.finite) {
    out.status = ControlStatus::kNotFinite;
    out.error = "dynamics or running cost returned NaN/Inf (at the " + control_law(phase)->name() + " control)";
    return out;
  }
  out.H = e.L + lambda.dot(e.f);
  out.Huu = Eigen::MatrixXd::Zero(m, m);
  out.at_bound.assign(m, true);
  out.ok = true;
  out.status = ControlStatus::kSolved;
  return out;
}

std::string IndirectMpbvp::residual_name(int row) const {
  return (row >= 0 && row < static_cast<int>(rows_.size())) ? rows_[row].what : Mpbvp::residual_name(row);
}

std::string IndirectMpbvp::parameter_name(int index) const {
  if (index >= param_offset_ && index < num_parameters_)
    return problem_.parameter_name(free_[index - param_offset_]) + " (scaled)";
  for (int e = 0; e < problem_.num_events(); ++e)
    if (time_index_[e] == index) return "time of " + problem_.event_name(e);
  for (int e = problem_.num_events() - 1; e >= 0; --e)
    if (index >= nu_offset_[e])
      return "nu[" + std::to_string(index - nu_offset_[e]) + "] of " + problem_.event_name(e);
  return Mpbvp::parameter_name(index);
}

std::string IndirectMpbvp::component_name(int phase, int i) const {
  const int n = problem_.num_states(phase), q = num_free_parameters();
  if (i < n) return problem_.state_name(phase, i);
  if (i < n + q) return "lambda_" + problem_.parameter_name(free_[i - n]);
  return "lambda_" + problem_.state_name(phase, i - n - q);
}

}  // namespace libopt
