#pragma once
// Scalar types for automatic differentiation: Eigen's forward-mode
// AutoDiffScalar for first derivatives, Jet2 (jet2.h: value, gradient and
// packed Hessian) for second derivatives in fixed sizes, and AutoDiffScalar
// nested in itself above them.
//
// Problem functions are written once as templates over the scalar type T and
// are evaluated with T = double and with first- and second-order AD types.
// The adapters (phase.h, event.h) pick the AD type by the number of
// differentiated variables: fixed-size derivative vectors of 1, 2, 8, 16 or
// 24 slots (no allocation, small objects), and above 24 dynamically sized
// ones (no limit on the size of a phase; slower, every operation allocates).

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
