#pragma once
// Scalar types for automatic differentiation (Eigen's forward-mode
// AutoDiffScalar, nested for second derivatives, as Drake does).
//
// Problem functions are written once as templates over the scalar type T and
// are evaluated with T = double, Ad1 (first derivatives) and Ad2 (first and
// second derivatives). Phase functions use derivative vectors of fixed
// maximum size, so evaluating them never allocates; boundary (event)
// functions are evaluated rarely and use dynamically sized vectors.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace libopt {

// Largest number of variables a phase function is differentiated for:
// states + controls + time + static parameters of one phase.
inline constexpr int kMaxPhaseVariables = 16;

// Vectors handed to problem functions: dynamic size with a fixed maximum,
// so that no evaluation allocates. A phase has at most kMaxPhaseVariables
// states, controls or path constraints.
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, kMaxPhaseVariables, 1>;

using AdDerivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxPhaseVariables, 1>;
using Ad1 = Eigen::AutoDiffScalar<AdDerivatives>;
using Ad2Derivatives = Eigen::Matrix<Ad1, Eigen::Dynamic, 1, 0, kMaxPhaseVariables, 1>;
using Ad2 = Eigen::AutoDiffScalar<Ad2Derivatives>;

// Fixed-size variants for phase functions of few variables: N derivative
// slots of which the first `count` are seeded (the rest stay zero). No size
// bookkeeping and small objects make them an order of magnitude faster than
// Ad1/Ad2 (e.g. the control solve, differentiated in the controls only).
template <int N>
using AdFixed1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
template <int N>
using AdFixed2 = Eigen::AutoDiffScalar<Eigen::Matrix<AdFixed1<N>, N, 1>>;

// Dynamically sized variants for event (boundary) functions.
using AdDynDerivatives = Eigen::VectorXd;
using AdDyn1 = Eigen::AutoDiffScalar<AdDynDerivatives>;
using AdDyn2Derivatives = Eigen::Matrix<AdDyn1, Eigen::Dynamic, 1>;
using AdDyn2 = Eigen::AutoDiffScalar<AdDyn2Derivatives>;

// The double value of any of the scalar types (for branching in problem
// code, e.g. on a regime boundary; never differentiate through it).
inline double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) { return value_of(x.value()); }

}  // namespace libopt
