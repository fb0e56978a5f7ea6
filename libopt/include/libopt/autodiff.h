#pragma once
// Scalar types for automatic differentiation: Eigen's forward-mode
// AutoDiffScalar for first derivatives, Jet2 (jet2.h: value, gradient and
// packed Hessian) for second derivatives in fixed sizes, and AutoDiffScalar
// nested in itself above them.
//
// Problem functions are written once as templates over the scalar type T and
// are evaluated with T = double and with first- and second-order AD types.
// The adapters (phase.h, event.h) pick the AD type by the number of
// differentiated variables: fixed sizes of 1, 2 and 8 slots, and 10, 12 and
// N for a type declaring kMaxAdVariables = N (with_ad_type, phase.h; no
// allocation), and above the largest dynamically sized ones (no limit on
// the size of a phase; slower, every operation allocates). univariate()
// below evaluates a function of one scalar in one slot.

#include <type_traits>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "libopt/jet2.h"

namespace libopt {

// Fixed-size AD types: N derivative slots of which the first `count` are
// seeded (the rest stay zero). Second order: Jet2, several times faster than
// AutoDiffScalar nested in itself (jet2.h says why).
template <int N>
using AdFixed1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
template <int N>
using AdFixed2 = Jet2<N>;

// Dynamically sized AD types: the fallback above the largest fixed size.
using AdDynDerivatives = Eigen::VectorXd;
using AdDyn1 = Eigen::AutoDiffScalar<AdDynDerivatives>;
using AdDyn2Derivatives = Eigen::Matrix<AdDyn1, Eigen::Dynamic, 1>;
using AdDyn2 = Eigen::AutoDiffScalar<AdDyn2Derivatives>;


// Inline capacity of Vec<double>: problem functions evaluated in double
// never allocate for vectors up to this size. Larger phases or events are
// evaluated in AdDyn1 without derivatives instead (values only).
inline constexpr int kVecCapacity = 32;

// Largest phase (states, controls, path constraints, and states + controls
// + 1 + parameters) the indirect layer's fixed-size workspaces hold
// (IndirectMpbvp rejects larger ones). The direct path has no such limit.
inline constexpr int kMaxPhaseVariables = 16;

namespace internal {
template <class T>
struct VecStorage {
  // AD vectors are handed out by the adapters from storage they reuse, so
  // they are dynamic (an AdFixed2<24> is 2.6 kB: a fixed maximum would put
  // hundreds of kB on the stack).
  static constexpr int capacity = Eigen::Dynamic;
};
template <>
struct VecStorage<double> {
  static constexpr int capacity = kVecCapacity;
};
}  // namespace internal

// Vectors handed to problem functions (x, u, p, dxdt, g, ψ): dynamic size;
// for double with the inline capacity kVecCapacity.
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, internal::VecStorage<T>::capacity, 1>;

// The double value of any of the scalar types (for branching in problem
// code, e.g. on a regime boundary; never differentiate through it).
inline double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) { return value_of(x.value()); }
template <int N>
double value_of(const Jet2<N>& x) { return x.value(); }

namespace internal {
// Jet2 of more than one variable (for one, univariate gains nothing).
template <class T>
struct IsMultiJet2 : std::false_type {};
template <int N>
struct IsMultiJet2<Jet2<N>> : std::bool_constant<(N > 1)> {};
template <class T, class = void>
struct IsFirstOrderAd : std::false_type {};
template <class D>
struct IsFirstOrderAd<Eigen::AutoDiffScalar<D>,
                      std::enable_if_t<std::is_same_v<typename D::Scalar, double>>>
    : std::true_type {};
}  // namespace internal

// f(a) for a function f of one scalar argument (an atmosphere model of
// altitude, a fit or table of Mach number), for any scalar type of a.
// In AD types f runs in a one-variable Jet2 (3 numbers: value, f', f'')
// and the result is composed with a's derivatives once (the chain rule),
// instead of carrying each of f's intermediates in all of a's slots (in
// a 10-variable Jet2, 66 numbers an operation: f's 30 operations cost 30
// such operations directly, one chain rule this way). The derivatives are the same up to
// rounding. `f` must accept any scalar type (a generic lambda or a
// template); with double, and with second-order types other than Jet2,
// it is called on a itself.
template <class T, class F>
T univariate(const T& a, F&& f) {
  if constexpr (internal::IsMultiJet2<T>::value) {
    const Jet2<1> r = f(Jet2<1>::variable(a.value(), 0));
    return T::chain(a, r.value(), r.gradient(0), r.hessian(0, 0));
  } else if constexpr (internal::IsFirstOrderAd<T>::value) {
    const Jet2<1> r = f(Jet2<1>::variable(a.value(), 0));
    return T(r.value(), r.gradient(0) * a.derivatives());
  } else {
    return f(a);
  }
}

// The same for a function of one argument with two results, called as
// f(a, r1, r2) (e.g. two aerodynamic coefficients of one Mach number).
template <class T, class F>
void univariate(const T& a, F&& f, T& r1, T& r2) {
  if constexpr (internal::IsMultiJet2<T>::value || internal::IsFirstOrderAd<T>::value) {
    Jet2<1> s1, s2;
    f(Jet2<1>::variable(value_of(a), 0), s1, s2);
    r1 = univariate(a, [&](const auto&) { return s1; });
    r2 = univariate(a, [&](const auto&) { return s2; });
  } else {
    f(a, r1, r2);
  }
}

}  // namespace libopt

namespace Eigen {

// atan2 of two fixed-size first-order AD scalars, in their own type.
// Eigen's overload returns a dynamically sized derivative vector, so every
// call would allocate (the direct transcription's callbacks allocate
// nothing: tests/solvers/direct/callback_allocations.cc). The arithmetic
// is Eigen's, term for term: the same values. Found by argument-dependent
// lookup and preferred as the more specialised template when both
// arguments are of this type (not expressions: write atan2(T(a), T(b))).
template <int N>
inline AutoDiffScalar<Matrix<double, N, 1>> atan2(const AutoDiffScalar<Matrix<double, N, 1>>& a,
                                                 const AutoDiffScalar<Matrix<double, N, 1>>& b) {
  using std::atan2;
  AutoDiffScalar<Matrix<double, N, 1>> ret;
  ret.value() = atan2(a.value(), b.value());
  const double squared_hypot = a.value() * a.value() + b.value() * b.value();
  ret.derivatives() = (a.derivatives() * b.value() - a.value() * b.derivatives()) / squared_hypot;
  return ret;
}

}  // namespace Eigen
