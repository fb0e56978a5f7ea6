#pragma once
// The switching function of a control on which the Hamiltonian is affine,
// and its time derivatives along the extremal, by automatic differentiation
// of the user's statement (singular arcs, libopt/multi_arc.h).
//
// With the physical Hamiltonian H = L + λᵀ f, affine in control i on
// [lo, hi], the switching function is S = ∂H/∂u_i = (H(hi) − H(lo)) /
// (hi − lo) (exact for an affine H, no derivative needed). Along the
// extremal flow (the control held at u)
//   v = (x, λ, t),  v' = Φ(v) = (f, −H_x, 1),
// the flow's second-order Taylor expansion v(s) = v + s a + s²/2 b with
// a = Φ(v) and b = DΦ(v) a gives
//   S(v(s)) = S + s Ṡ + s²/2 S̈ + O(s³),
// exactly the derivatives the singular arc needs. By forward AD:
//   * a: f and H_x from one gradient level over x;
//   * b: the same with the point moved along a by a dual number (two levels);
//   * S(v(s)) with s a second-order univariate AD scalar (two levels).
// Third derivatives of f and L in all, with no nesting beyond the two levels
// the phase adapters already use; one new instantiation of the user's
// functions (the gradient over a dual number).
//
// Only phases stated with make_switching_phase() have this: make_phase()
// stays the default, and the multi-arc formulation asks for it where an arc
// is singular.

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/phase.h"

namespace libopt {

// S = ∂H/∂u_i, Ṡ, S̈ at one point (physical units), the control held at u.
struct SwitchingValues {
  double S = 0.0, S1 = 0.0, S2 = 0.0;
};

class SwitchingModel {
 public:
  virtual ~SwitchingModel() = default;
  // States + 1 at most (the gradient over x of the flow).
  static constexpr int kMaxStates = 7;
  // Control i affine on [lo, hi]; the other controls at u. False (with a
  // message) when there are too many states or a value is not finite.
  virtual bool switching(int control, double lo, double hi, double t, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& lambda, const Eigen::VectorXd& u, const Eigen::VectorXd& p,
                         SwitchingValues* out, std::string* error) const = 0;
};

namespace internal {

// H = L + λᵀ f at (t, x, u) in any scalar type, λ of the same type.
template <class P, class T>
T hamiltonian_value(const P& phase, const T& t, const Vec<T>& x, const Vec<T>& lambda, const Vec<T>& u,
                    const Vec<T>& p) {
  const int n = static_cast<int>(x.size());
  Vec<T> f(n);
  phase.dynamics(t, x, u, p, f);
  T H = T(0.0);
  if constexpr (HasRunningCost<P>::value) H = phase.running_cost(t, x, u, p);
  for (int i = 0; i < n; ++i) H += lambda(i) * f(i);
  return H;
}

// S = (H(hi) − H(lo)) / (hi − lo) in control i.
template <class P, class T>
T switching_value(const P& phase, int control, double lo, double hi, const T& t, const Vec<T>& x,
                  const Vec<T>& lambda, const Eigen::VectorXd& u, const Eigen::VectorXd& p) {
  Vec<T> ut(u.size()), pt(p.size());
  for (Eigen::Index j = 0; j < u.size(); ++j) ut(j) = T(u(j));
  for (Eigen::Index j = 0; j < p.size(); ++j) pt(j) = T(p(j));
  ut(control) = T(hi);
  const T Hh = hamiltonian_value(phase, t, x, lambda, ut, pt);
  ut(control) = T(lo);
  const T Hl = hamiltonian_value(phase, t, x, lambda, ut, pt);
  return (Hh - Hl) / (hi - lo);
}

// Φ = (f, −H_x) at (x, λ, t) (scalar T of at most one AD level), by a
// gradient over x.
template <class P, class T>
void extremal_field(const P& phase, const T& t, const Vec<T>& x, const Vec<T>& lambda, const Eigen::VectorXd& u,
                    const Eigen::VectorXd& p, Vec<T>& f, Vec<T>& minus_Hx) {
  constexpr int N = SwitchingModel::kMaxStates + 1;
  using Der = Eigen::Matrix<T, N, 1>;
  using G = Eigen::AutoDiffScalar<Der>;
  const int n = static_cast<int>(x.size());
  Vec<G> xg(n), ug(u.size()), pg(p.size()), fg(n);
  for (int i = 0; i < n; ++i) {
    Der d = Der::Zero();
    d(i) = T(1.0);
    xg(i) = G(x(i), d);
  }
  for (Eigen::Index j = 0; j < u.size(); ++j) ug(j) = G(T(u(j)), Der::Zero());
  for (Eigen::Index j = 0; j < p.size(); ++j) pg(j) = G(T(p(j)), Der::Zero());
  const G tg(t, Der::Zero());
  phase.dynamics(tg, xg, ug, pg, fg);
  G H(T(0.0), Der::Zero());
  if constexpr (HasRunningCost<P>::value) H = phase.running_cost(tg, xg, ug, pg);
  for (int i = 0; i < n; ++i) H += fg(i) * lambda(i);
  f.resize(n);
  minus_Hx.resize(n);
  for (int i = 0; i < n; ++i) {
    f(i) = fg(i).value();
    minus_Hx(i) = -H.derivatives()(i);
  }
}

}  // namespace internal

template <class UserPhase>
class SwitchingPhaseAdapter final : public PhaseModel, public SwitchingModel {
 public:
  explicit SwitchingPhaseAdapter(UserPhase phase) : inner_(phase), phase_(std::move(phase)) {}
  int num_states() const override { return inner_.num_states(); }
  int num_controls() const override { return inner_.num_controls(); }
  int num_path_constraints() const override { return inner_.num_path_constraints(); }
  bool has_running_cost() const override { return inner_.has_running_cost(); }
  bool control_guess(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd& p, Eigen::VectorXd& u) const override {
    return inner_.control_guess(t, x, lambda, p, u);
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& u,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order, PhaseVariables vars,
                const PhaseWeights* weights, PhaseEvaluation* out) const override {
    inner_.evaluate(t, x, u, p, order, vars, weights, out);
  }

  bool switching(int control, double lo, double hi, double t, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& lambda, const Eigen::VectorXd& u, const Eigen::VectorXd& p,
                 SwitchingValues* out, std::string* error) const override {
    const int n = num_states();
    if (n > kMaxStates) {
      if (error)
        *error = "switching-function derivatives hold at most " + std::to_string(kMaxStates) + " states (" +
                 std::to_string(n) + " given)";
      return false;
    }
    using D = AdFixed1<1>;   // the dual number moving the point along a
    using S2 = AdFixed2<1>;  // s, to second order
    // a = Φ(v).
    Vec<double> xv = x, lv = lambda, fa, ma;
    internal::extremal_field(phase_, t, xv, lv, u, p, fa, ma);
    // b = DΦ(v) a: Φ at v + r a, derivative in r.
    Vec<D> xd(n), ld(n), fb, mb;
    for (int i = 0; i < n; ++i) {
      xd(i) = D(x(i), Eigen::Matrix<double, 1, 1>(fa(i)));
      ld(i) = D(lambda(i), Eigen::Matrix<double, 1, 1>(ma(i)));
    }
    internal::extremal_field(phase_, D(t, Eigen::Matrix<double, 1, 1>(1.0)), xd, ld, u, p, fb, mb);
    // S at v + s a + s²/2 b (t + s: its b is 0).
    S2 s;
    internal::seed(s, 0.0, 0, 1);
    Vec<S2> xs(n), ls(n);
    for (int i = 0; i < n; ++i) {
      xs(i) = x(i) + s * fa(i) + (0.5 * fb(i).derivatives()(0)) * s * s;
      ls(i) = lambda(i) + s * ma(i) + (0.5 * mb(i).derivatives()(0)) * s * s;
    }
    const S2 ts = t + s;
    const S2 Sv = internal::switching_value(phase_, control, lo, hi, ts, xs, ls, u, p);
    out->S = Sv.value();
    out->S1 = Sv.gradient(0);
    out->S2 = Sv.hessian(0, 0);
    if (!std::isfinite(out->S) || !std::isfinite(out->S1) || !std::isfinite(out->S2)) {
      if (error) *error = "switching-function derivatives are not finite";
      return false;
    }
    return true;
  }

 private:
  PhaseAdapter<UserPhase> inner_;
  UserPhase phase_;
};

// A phase statement (as for make_phase) that also provides the switching
// function's derivatives, for singular arcs.
template <class UserPhase>
std::shared_ptr<const PhaseModel> make_switching_phase(UserPhase phase) {
  return std::make_shared<SwitchingPhaseAdapter<UserPhase>>(std::move(phase));
}

}  // namespace libopt
