#pragma once
// One phase of a multi-phase optimal-control problem, as the user states it:
// dynamics x' = f(t, x, u, p), running cost L(t, x, u, p) and path
// constraints g(t, x, u, p) <= 0, written once as templates over the scalar
// type. make_phase() wraps such a statement into a PhaseModel that
// evaluates values, first and second derivatives by automatic
// differentiation. Nothing here knows about costates or solvers.
//
// A user phase is any copyable type with
//   int num_states() const;  int num_controls() const;
//   template <class T> void dynamics(const T& t, const Vec<T>& x,
//       const Vec<T>& u, const Vec<T>& p, Vec<T>& dxdt) const;
// and optionally
//   template <class T> T running_cost(t, x, u, p) const;           // L
//   int num_path_constraints() const;
//   template <class T> void path_constraints(t, x, u, p, Vec<T>& g) const;
//   bool control_guess(double t, const Eigen::VectorXd& x,
//       const Eigen::VectorXd& lambda, const Eigen::VectorXd& p,
//       Eigen::VectorXd& u) const;   // closed-form hook for the indirect
//                                    // path's control solve (a start point)
//   static constexpr int kMaxAdVariables = 16;  // states + controls + 1 +
//       parameters of the largest use: compiles a fixed-size AD class of
//       that size (fast); without it phases above 8 variables use the
//       dynamically sized AD types (any size, slower, allocating). See
//       with_ad_type. Event types may declare it too (event.h).
// In problem code, call atan2 on scalars, not expressions: atan2(T(a), T(b))
// (autodiff.h: Eigen's own overload for expressions allocates).

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "libopt/autodiff.h"

namespace libopt {

// Which inputs a derivative evaluation differentiates.
enum class PhaseVariables {
  kAll,       // w = (x, u, t, p), in that order
  kControls,  // w = u
};

enum class DerivativeOrder { kValue, kFirst, kSecond };

// Weights of the scalar S = w_L L + w_fᵀ f + w_gᵀ g whose Hessian a
// second-order evaluation returns (e.g. S = H with w_L = 1, w_f = λ).
struct PhaseWeights {
  double running_cost = 0.0;
  Eigen::VectorXd dynamics;          // size num_states (empty: zero)
  Eigen::VectorXd path_constraints;  // size num_path_constraints (empty: zero)
};

// Results of a phase evaluation; derivative columns follow PhaseVariables.
struct PhaseEvaluation {
  Eigen::VectorXd f;             // dynamics
  Eigen::MatrixXd df;            // ∂f/∂w
  double L = 0.0;                // running cost
  Eigen::RowVectorXd dL;         // ∂L/∂w
  Eigen::VectorXd g;             // path constraints (g <= 0)
  Eigen::MatrixXd dg;            // ∂g/∂w
  Eigen::MatrixXd hessian;       // ∂²S/∂w² for the weights given
  bool finite = true;            // false if any output is NaN or Inf
};

class PhaseModel {
 public:
  virtual ~PhaseModel() = default;
  virtual int num_states() const = 0;
  virtual int num_controls() const = 0;
  virtual int num_path_constraints() const = 0;
  virtual bool has_running_cost() const = 0;
  // Number of differentiated variables for `vars` with `num_parameters` static parameters.
  int num_variables(PhaseVariables vars, int num_parameters) const {
    return vars == PhaseVariables::kControls
               ? num_controls()
               : num_states() + num_controls() + 1 + num_parameters;
  }
  // Evaluates f, L, g (and derivatives up to `order`) at (t, x, u, p).
  // `weights` is used only for kSecond. Thread-safe: no state is modified.
  virtual void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& u,
                        const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                        PhaseVariables vars, const PhaseWeights* weights,
                        PhaseEvaluation* out) const = 0;
  // The user's closed-form control hook; false when the phase has none.
  virtual bool control_guess(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                             const Eigen::VectorXd& p, Eigen::VectorXd& u) const = 0;
};

namespace internal {

template <class P, class = void>
struct HasRunningCost : std::false_type {};
template <class P>
struct HasRunningCost<P, std::void_t<decltype(std::declval<const P&>().running_cost(
                             std::declval<const double&>(), std::declval<const Vec<double>&>(),
                             std::declval<const Vec<double>&>(),
                             std::declval<const Vec<double>&>()))>> : std::true_type {};

template <class P, class = void>
struct HasPathConstraints : std::false_type {};
template <class P>
struct HasPathConstraints<P, std::void_t<decltype(std::declval<const P&>().num_path_constraints())>>
    : std::true_type {};

template <class P, class = void>
struct HasControlGuess : std::false_type {};
template <class P>
struct HasControlGuess<P, std::void_t<decltype(std::declval<const P&>().control_guess(
                              0.0, std::declval<const Eigen::VectorXd&>(),
                              std::declval<const Eigen::VectorXd&>(),
                              std::declval<const Eigen::VectorXd&>(),
                              std::declval<Eigen::VectorXd&>()))>> : std::true_type {};

// Seeds scalar `s` of a dynamically sized AD type as variable `index` of
// `count` with value `v` (index < 0: a constant).
void seed(AdDyn1& s, double v, int index, int count);
void seed(AdDyn2& s, double v, int index, int count);
// Reads value / gradient / Hessian of a result (sizes may be zero for
// results the user built from constants only).
double ad_value(const AdDyn1& s);
double ad_value(const AdDyn2& s);
void ad_gradient(const AdDyn1& s, int count, double* row);
void ad_gradient(const AdDyn2& s, int count, double* row);
void ad_hessian(const AdDyn2& s, int count, Eigen::MatrixXd& h);
// Whether every output an evaluation of `order` wrote is finite (the
// others may be left from an earlier evaluation into the same object and
// do not count).
bool all_finite(const PhaseEvaluation& e, DerivativeOrder order);
// Gives every derivative vector of `s` (at both levels) the full size
// `count`, filling with zeros. Results the user built from constants carry
// empty derivative vectors, and Eigen's AutoDiffScalar mis-sizes sums such
// as `full + w * empty` of nested types; normalised operands avoid that.
void normalize(AdDyn1& s, int count);
void normalize(AdDyn2& s, int count);

// The same for the fixed-size types (count ≤ N; slots beyond count are 0).
template <int N>
void seed(AdFixed1<N>& s, double v, int index, int) {
  s.value() = v;
  s.derivatives().setZero();
  if (index >= 0) s.derivatives()(index) = 1.0;
}
template <int N>
void seed(AdFixed2<N>& s, double v, int index, int) {
  s.set_variable(v, index);
}
template <int N>
double ad_value(const AdFixed1<N>& s) { return s.value(); }
template <int N>
double ad_value(const AdFixed2<N>& s) { return s.value(); }
template <int N>
void ad_gradient(const AdFixed1<N>& s, int count, double* row) {
  for (int j = 0; j < count; ++j) row[j] = s.derivatives()(j);
}
template <int N>
void ad_gradient(const AdFixed2<N>& s, int count, double* row) {
  for (int j = 0; j < count; ++j) row[j] = s.gradient(j);
}
template <int N>
void ad_hessian(const AdFixed2<N>& s, int count, Eigen::MatrixXd& h) {
  h.resize(count, count);
  for (int j = 0; j < count; ++j)
    for (int i = 0; i <= j; ++i) h(i, j) = h(j, i) = s.hessian(i, j);
}
template <int N>
void normalize(AdFixed1<N>&, int) {}
template <int N>
void normalize(AdFixed2<N>&, int) {}

// The largest fixed-size AD class compiled for a user type: 8 variables
// unless the type declares `static constexpr int kMaxAdVariables = N;`
// (e.g. 16 or 24 for a 3-D phase). Every class is a full instantiation of
// the user's functions with AD types (first order and Jet2), so only the ones a statement
// can use are compiled: a phase of up to 8 variables costs the 1, 2, 6 and
// 8 classes; a declared N adds one class of N (and one of 12 when N > 12);
// above the largest compiled class the dynamically sized type serves any
// size (no cap, slower).
template <class P, class = void>
struct DeclaredAdVariables : std::integral_constant<int, 8> {};
template <class P>
struct DeclaredAdVariables<P, std::void_t<decltype(P::kMaxAdVariables)>>
    : std::integral_constant<int, P::kMaxAdVariables> {};

// Calls `f` with a value of the smallest AD type of order `order` (1 or 2)
// that holds `nv` variables: fixed sizes 1, 2 and 6 (second order), 8, 10
// (second order) and 12 when `Large` is above 12, and `Large` when above 8;
// else the dynamically sized type. `f` receives a default-constructed
// scalar only for its type.
template <int Order, int Large = 8, class F>
void with_ad_type(int nv, F&& f) {
  static_assert(Large >= 8, "kMaxAdVariables below 8: the 8-variable class is always compiled");
  if constexpr (Order == 1) {
    if (nv <= 8) {
      f(AdFixed1<8>());
      return;
    }
    if constexpr (Large > 12) {
      if (nv <= 12) {
        f(AdFixed1<12>());
        return;
      }
    }
    if constexpr (Large > 8) {
      if (nv <= Large) {
        f(AdFixed1<Large>());
        return;
      }
    }
    f(AdDyn1());
  } else {
    if (nv == 1) {
      f(AdFixed2<1>());
      return;
    }
    if (nv == 2) {
      f(AdFixed2<2>());
      return;
    }
    // A second-order scalar holds 1 + n + n(n+1)/2 numbers: 28 in the
    // 6-slot class against 45 in the 8-slot one, for the small phases
    // (the orbit transfer: 4 states, 1 control and time; the planar
    // ascent's 7 variables stay in the 8-slot class, where a 7-slot one
    // saved 8 % of its Hessian block only, benchmarks/README.md).
    if (nv <= 6) {
      f(AdFixed2<6>());
      return;
    }
    if (nv <= 8) {
      f(AdFixed2<8>());
      return;
    }
    // An AD scalar's cost grows with its slots (a second-order one as their
    // square): classes between 8 and a large declared size save on phases
    // of 9 to 12 variables (e.g. the 3-D ascent: 7 states, 2 controls and
    // time are 10, 66 numbers a scalar against 91 in the 12-slot class).
    if constexpr (Large > 12) {
      if (nv <= 10) {
        f(AdFixed2<10>());
        return;
      }
      if (nv <= 12) {
        f(AdFixed2<12>());
        return;
      }
    }
    if constexpr (Large > 8) {
      if (nv <= Large) {
        f(AdFixed2<Large>());
        return;
      }
    }
    f(AdDyn2());
  }
}

// Vectors of AD scalars reused across evaluations on one thread, per
// scalar type (Tag keeps phase and event evaluations apart) and per pattern
// of vector sizes (`sizes`, e.g. states, controls, parameters): a vector
// resized in turn between the sizes of two phases or events would
// reallocate on every call, so each pattern keeps its own, and evaluating
// never allocates once the sizes are known.
template <class S, int Tag = 0>
struct AdScratch {
  Vec<S> a, b, c, d, e;
  S s0, s1, s2;
  std::array<int, 4> sizes{};
  static AdScratch& get(const std::array<int, 4>& sizes) {
    thread_local std::vector<std::unique_ptr<AdScratch>> cache;
    for (const auto& s : cache)
      if (s->sizes == sizes) return *s;
    cache.push_back(std::make_unique<AdScratch>());
    cache.back()->sizes = sizes;
    return *cache.back();
  }
};

// Second-order scalar types: Jet2, or AD scalars as derivative entries.
template <class S>
struct IsSecondOrder : std::bool_constant<!std::is_same_v<typename S::DerType::Scalar, double>> {};
template <int N>
struct IsSecondOrder<Jet2<N>> : std::true_type {};
template <class S>
inline constexpr bool kSecondOrder = IsSecondOrder<S>::value;

}  // namespace internal

template <class UserPhase>
class PhaseAdapter final : public PhaseModel {
 public:
  explicit PhaseAdapter(UserPhase phase) : phase_(std::move(phase)) {}

  int num_states() const override { return phase_.num_states(); }
  int num_controls() const override { return phase_.num_controls(); }
  int num_path_constraints() const override {
    if constexpr (internal::HasPathConstraints<UserPhase>::value) {
      return phase_.num_path_constraints();
    } else {
      return 0;
    }
  }
  bool has_running_cost() const override { return internal::HasRunningCost<UserPhase>::value; }

  bool control_guess(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd& p, Eigen::VectorXd& u) const override {
    if constexpr (internal::HasControlGuess<UserPhase>::value) {
      return phase_.control_guess(t, x, lambda, p, u);
    } else {
      (void)t, (void)x, (void)lambda, (void)p, (void)u;
      return false;
    }
  }

  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& u,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                PhaseVariables vars, const PhaseWeights* weights,
                PhaseEvaluation* out) const override {
    const int nv = num_variables(vars, static_cast<int>(p.size()));
    switch (order) {
      case DerivativeOrder::kValue:
        if (std::max({x.size(), u.size(), p.size(), Eigen::Index(num_path_constraints())}) <=
            kVecCapacity) {
          evaluate_values(t, x, u, p, out);
        } else {
          // Beyond Vec<double>'s inline capacity: AD without derivatives.
          evaluate_ad<AdDyn1>(t, x, u, p, vars, nullptr, out, /*values_only=*/true);
        }
        break;
      case DerivativeOrder::kFirst:
        internal::with_ad_type<1, internal::DeclaredAdVariables<UserPhase>::value>(nv, [&](auto s) {
          evaluate_ad<decltype(s)>(t, x, u, p, vars, nullptr, out);
        });
        break;
      case DerivativeOrder::kSecond:
        // The control solve differentiates in one or two controls only.
        internal::with_ad_type<2, internal::DeclaredAdVariables<UserPhase>::value>(nv, [&](auto s) {
          evaluate_ad<decltype(s)>(t, x, u, p, vars, weights, out);
        });
        break;
    }
    out->finite = internal::all_finite(*out, order);
  }

  const UserPhase& user_phase() const { return phase_; }

 private:
  template <class T>
  void call(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p, Vec<T>& f, T& L,
            Vec<T>& g) const {
    f.resize(num_states());
    phase_.dynamics(t, x, u, p, f);
    if constexpr (internal::HasRunningCost<UserPhase>::value) {
      L = phase_.running_cost(t, x, u, p);
    } else {
      L = T(0.0);
    }
    g.resize(num_path_constraints());
    if constexpr (internal::HasPathConstraints<UserPhase>::value) {
      if (g.size() > 0) phase_.path_constraints(t, x, u, p, g);
    }
  }

  void evaluate_values(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& u,
                       const Eigen::Ref<const Eigen::VectorXd>& p, PhaseEvaluation* out) const {
    Vec<double> xv = x, uv = u, pv = p, f, g;
    double L = 0.0;
    call(t, xv, uv, pv, f, L, g);
    out->f = f;
    out->L = L;
    out->g = g;
  }

  template <class S>
  void evaluate_ad(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& u,
                   const Eigen::Ref<const Eigen::VectorXd>& p, PhaseVariables vars,
                   const PhaseWeights* weights, PhaseEvaluation* out,
                   bool values_only = false) const {
    const int n = num_states(), m = num_controls(), np = static_cast<int>(p.size());
    const bool all = vars == PhaseVariables::kAll && !values_only;
    const int nv = values_only ? 0 : num_variables(vars, np);
    internal::AdScratch<S>& scratch = internal::AdScratch<S>::get({n, m, np, num_path_constraints()});
    Vec<S>&xs = scratch.a, &us = scratch.b, &ps = scratch.c, &f = scratch.d, &g = scratch.e;
    S &ts = scratch.s0, &L = scratch.s1;
    xs.resize(n);
    us.resize(m);
    ps.resize(np);
    int k = 0;
    for (int i = 0; i < n; ++i) internal::seed(xs(i), x(i), all ? k++ : -1, nv);
    for (int i = 0; i < m; ++i) internal::seed(us(i), u(i), values_only ? -1 : k++, nv);
    internal::seed(ts, t, all ? k++ : -1, nv);
    for (int i = 0; i < np; ++i) internal::seed(ps(i), p(i), all ? k++ : -1, nv);
    call(ts, xs, us, ps, f, L, g);
    for (int i = 0; i < f.size(); ++i) internal::normalize(f(i), nv);
    for (int i = 0; i < g.size(); ++i) internal::normalize(g(i), nv);
    internal::normalize(L, nv);

    const int ng = static_cast<int>(g.size());
    if (values_only) {
      out->f.resize(n);
      out->g.resize(ng);
      for (int i = 0; i < n; ++i) out->f(i) = internal::ad_value(f(i));
      for (int i = 0; i < ng; ++i) out->g(i) = internal::ad_value(g(i));
      out->L = internal::ad_value(L);
      return;
    }
    out->f.resize(n);
    out->df.resize(n, nv);
    out->dL.resize(nv);
    out->g.resize(ng);
    out->dg.resize(ng, nv);
    // df, dg are column-major: gradients go through a row buffer (a
    // std::vector: it keeps its capacity when phases of fewer variables
    // follow, so evaluating does not allocate).
    thread_local std::vector<double> row;
    row.resize(static_cast<size_t>(nv));
    for (int i = 0; i < n; ++i) {
      out->f(i) = internal::ad_value(f(i));
      internal::ad_gradient(f(i), nv, row.data());
      out->df.row(i) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), nv);
    }
    out->L = internal::ad_value(L);
    internal::ad_gradient(L, nv, out->dL.data());
    for (int i = 0; i < ng; ++i) {
      out->g(i) = internal::ad_value(g(i));
      internal::ad_gradient(g(i), nv, row.data());
      out->dg.row(i) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), nv);
    }
    if constexpr (internal::kSecondOrder<S>) {
      // Hessian of the weighted sum S = w_L L + w_fᵀ f + w_gᵀ g, formed in
      // Ad2 arithmetic so that only one Hessian is extracted.
      S& sum = scratch.s2;
      internal::seed(sum, 0.0, -1, nv);
      if (weights) {
        if (weights->running_cost != 0.0) sum += weights->running_cost * L;
        for (int i = 0; i < weights->dynamics.size(); ++i)
          if (weights->dynamics(i) != 0.0) sum += weights->dynamics(i) * f(i);
        for (int i = 0; i < weights->path_constraints.size(); ++i)
          if (weights->path_constraints(i) != 0.0) sum += weights->path_constraints(i) * g(i);
      }
      internal::ad_hessian(sum, nv, out->hessian);
    }
  }

  UserPhase phase_;
};

// Wraps a user phase statement (see the top of this file).
template <class UserPhase>
std::shared_ptr<const PhaseModel> make_phase(UserPhase phase) {
  return std::make_shared<PhaseAdapter<UserPhase>>(std::move(phase));
}

}  // namespace libopt
