#pragma once
// Jet2<N>: a second-order forward-mode AD scalar in N variables — its value,
// gradient and Hessian (the upper triangle, packed row by row).
//
// Why not Eigen's AutoDiffScalar nested in itself: that carries N + 1
// first-order scalars of N + 1 doubles each ((N + 1)² numbers, every mixed
// second derivative twice) and builds each operation from expression
// templates over them. Jet2 carries 1 + N + N(N + 1)/2 numbers and applies
// the chain rule once per operation,
//   φ(a):   ∇ = φ' ∇a,            H = φ' Ha + φ'' ∇a ∇aᵀ,
//   ψ(a,b): ∇ = ψ_a ∇a + ψ_b ∇b,  H = ψ_a Ha + ψ_b Hb + ψ_aa ∇a∇aᵀ
//                                     + ψ_bb ∇b∇bᵀ + ψ_ab (∇a∇bᵀ + ∇b∇aᵀ),
// in plain loops over fixed N that the compiler unrolls: for the 8-slot
// class a Hessian evaluation runs several times faster than the nested type.
//
// Problem functions written for Eigen's AutoDiffScalar work unchanged: the
// arithmetic operators, comparisons (on the value) and the usual <cmath>
// functions are found by argument-dependent lookup (`using std::sin;
// sin(x)`), and Eigen's NumTraits make Eigen matrices of Jet2 work
// (norm, dot, products with double matrices).
#include <cmath>

#include <Eigen/Core>

namespace libopt {

template <int N>
class Jet2 {
  static_assert(N >= 1, "Jet2 needs at least one variable");

 public:
  static constexpr int kPacked = N * (N + 1) / 2;

  // A constant: zero gradient and Hessian.
  Jet2() : Jet2(0.0) {}
  Jet2(double value) : v_(value) {  // NOLINT: implicit, like a double
    for (double& x : g_) x = 0.0;
    for (double& x : h_) x = 0.0;
  }
  // Variable `index` (0 ≤ index < N) at `value`; index < 0: a constant.
  static Jet2 variable(double value, int index) {
    Jet2 r(NoInit{});
    r.set_variable(value, index);
    return r;
  }
  // Makes this scalar variable `index` at `value` in place (no temporary
  // of 1 + N + N(N + 1)/2 numbers to copy, as seeding does per point).
  void set_variable(double value, int index) {
    v_ = value;
    for (double& x : g_) x = 0.0;
    for (double& x : h_) x = 0.0;
    if (index >= 0 && index < N) g_[index] = 1.0;
  }

  double value() const { return v_; }
  double gradient(int i) const { return g_[i]; }
  // ∂²/∂w_i∂w_j (symmetric).
  double hessian(int i, int j) const { return i <= j ? h_[packed(i, j)] : h_[packed(j, i)]; }

  Jet2& operator+=(const Jet2& b) {
    v_ += b.v_;
    for (int i = 0; i < N; ++i) g_[i] += b.g_[i];
    for (int k = 0; k < kPacked; ++k) h_[k] += b.h_[k];
    return *this;
  }
  Jet2& operator-=(const Jet2& b) {
    v_ -= b.v_;
    for (int i = 0; i < N; ++i) g_[i] -= b.g_[i];
    for (int k = 0; k < kPacked; ++k) h_[k] -= b.h_[k];
    return *this;
  }
  Jet2& operator+=(double b) {
    v_ += b;
    return *this;
  }
  Jet2& operator-=(double b) {
    v_ -= b;
    return *this;
  }
  Jet2& operator*=(double b) {
    v_ *= b;
    for (int i = 0; i < N; ++i) g_[i] *= b;
    for (int k = 0; k < kPacked; ++k) h_[k] *= b;
    return *this;
  }
  Jet2& operator/=(double b) { return *this *= 1.0 / b; }
  Jet2& operator*=(const Jet2& b) { return *this = *this * b; }
  Jet2& operator/=(const Jet2& b) { return *this = *this / b; }

  // The chain rule of a function of one argument with value f and
  // derivatives d1, d2 at a.
  static Jet2 chain(const Jet2& a, double f, double d1, double d2) {
    Jet2 r(NoInit{});
    r.v_ = f;
    for (int i = 0; i < N; ++i) r.g_[i] = d1 * a.g_[i];
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = d2 * a.g_[i];
      for (int j = i; j < N; ++j, ++k) r.h_[k] = d1 * a.h_[k] + ai * a.g_[j];
    }
    return r;
  }
  // The chain rule of a function of two arguments: value f, first
  // derivatives fa, fb, second derivatives faa, fab, fbb at (a, b).
  static Jet2 chain(const Jet2& a, const Jet2& b, double f, double fa, double fb, double faa, double fab,
                    double fbb) {
    Jet2 r(NoInit{});
    r.v_ = f;
    for (int i = 0; i < N; ++i) r.g_[i] = fa * a.g_[i] + fb * b.g_[i];
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = a.g_[i], bi = b.g_[i];
      const double pa = faa * ai + fab * bi, pb = fab * ai + fbb * bi;
      for (int j = i; j < N; ++j, ++k) r.h_[k] = fa * a.h_[k] + fb * b.h_[k] + pa * a.g_[j] + pb * b.g_[j];
    }
    return r;
  }

  friend Jet2 operator*(const Jet2& a, const Jet2& b) {
    Jet2 r(NoInit{});
    r.v_ = a.v_ * b.v_;
    for (int i = 0; i < N; ++i) r.g_[i] = a.v_ * b.g_[i] + b.v_ * a.g_[i];
    int k = 0;
    for (int i = 0; i < N; ++i) {
      const double ai = a.g_[i], bi = b.g_[i];
      for (int j = i; j < N; ++j, ++k) r.h_[k] = a.v_ * b.h_[k] + b.v_ * a.h_[k] + ai * b.g_[j] + bi * a.g_[j];
    }
    return r;
  }
  friend Jet2 operator/(const Jet2& a, const Jet2& b) {
    const double ib = 1.0 / b.v_, q = a.v_ * ib;
    // ψ = a/b: ψ_a = 1/b, ψ_b = −a/b², ψ_aa = 0, ψ_ab = −1/b², ψ_bb = 2a/b³.
    return chain(a, b, q, ib, -q * ib, 0.0, -ib * ib, 2.0 * q * ib * ib);
  }
  friend Jet2 operator-(const Jet2& a) {
    Jet2 r(NoInit{});
    r.v_ = -a.v_;
    for (int i = 0; i < N; ++i) r.g_[i] = -a.g_[i];
    for (int k = 0; k < kPacked; ++k) r.h_[k] = -a.h_[k];
    return r;
  }
  friend Jet2 operator+(const Jet2& a) { return a; }

 private:
  struct NoInit {};
  explicit Jet2(NoInit) {}
  static constexpr int packed(int i, int j) { return i * N - i * (i - 1) / 2 + (j - i); }

  double v_;
  double g_[N];
  double h_[kPacked];
};

// Sums, differences and products with doubles.
template <int N>
Jet2<N> operator+(Jet2<N> a, const Jet2<N>& b) { return a += b; }
template <int N>
Jet2<N> operator-(Jet2<N> a, const Jet2<N>& b) { return a -= b; }
template <int N>
Jet2<N> operator+(Jet2<N> a, double b) { return a += b; }
template <int N>
Jet2<N> operator+(double a, Jet2<N> b) { return b += a; }
template <int N>
Jet2<N> operator-(Jet2<N> a, double b) { return a -= b; }
template <int N>
Jet2<N> operator-(double a, const Jet2<N>& b) { return -b + a; }
template <int N>
Jet2<N> operator*(Jet2<N> a, double b) { return a *= b; }
template <int N>
Jet2<N> operator*(double a, Jet2<N> b) { return b *= a; }
template <int N>
Jet2<N> operator/(Jet2<N> a, double b) { return a /= b; }
template <int N>
Jet2<N> operator/(double a, const Jet2<N>& b) {
  const double ib = 1.0 / b.value();
  return Jet2<N>::chain(b, a * ib, -a * ib * ib, 2.0 * a * ib * ib * ib);
}

// Comparisons, on the value (as Eigen's AutoDiffScalar compares).
#define LIBOPT_JET2_COMPARISON(op)                                                              \
  template <int N>                                                                              \
  bool operator op(const Jet2<N>& a, const Jet2<N>& b) { return a.value() op b.value(); }       \
  template <int N>                                                                              \
  bool operator op(const Jet2<N>& a, double b) { return a.value() op b; }                       \
  template <int N>                                                                              \
  bool operator op(double a, const Jet2<N>& b) { return a op b.value(); }
LIBOPT_JET2_COMPARISON(<)
LIBOPT_JET2_COMPARISON(<=)
LIBOPT_JET2_COMPARISON(>)
LIBOPT_JET2_COMPARISON(>=)
LIBOPT_JET2_COMPARISON(==)
LIBOPT_JET2_COMPARISON(!=)
#undef LIBOPT_JET2_COMPARISON

// Elementary functions.
template <int N>
Jet2<N> sqrt(const Jet2<N>& a) {
  const double s = std::sqrt(a.value()), d1 = 0.5 / s;
  return Jet2<N>::chain(a, s, d1, -0.5 * d1 / a.value());
}
template <int N>
Jet2<N> cbrt(const Jet2<N>& a) {
  const double c = std::cbrt(a.value()), d1 = c / (3.0 * a.value());
  return Jet2<N>::chain(a, c, d1, -2.0 * d1 / (3.0 * a.value()));
}
template <int N>
Jet2<N> exp(const Jet2<N>& a) {
  const double e = std::exp(a.value());
  return Jet2<N>::chain(a, e, e, e);
}
template <int N>
Jet2<N> log(const Jet2<N>& a) {
  const double i = 1.0 / a.value();
  return Jet2<N>::chain(a, std::log(a.value()), i, -i * i);
}
template <int N>
Jet2<N> log10(const Jet2<N>& a) {
  return log(a) * (1.0 / std::log(10.0));
}
template <int N>
Jet2<N> sin(const Jet2<N>& a) {
  const double s = std::sin(a.value());
  return Jet2<N>::chain(a, s, std::cos(a.value()), -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& a) {
  const double c = std::cos(a.value());
  return Jet2<N>::chain(a, c, -std::sin(a.value()), -c);
}
template <int N>
Jet2<N> tan(const Jet2<N>& a) {
  const double t = std::tan(a.value()), d1 = 1.0 + t * t;
  return Jet2<N>::chain(a, t, d1, 2.0 * t * d1);
}
template <int N>
Jet2<N> asin(const Jet2<N>& a) {
  const double x = a.value(), d1 = 1.0 / std::sqrt(1.0 - x * x);
  return Jet2<N>::chain(a, std::asin(x), d1, x * d1 * d1 * d1);
}
template <int N>
Jet2<N> acos(const Jet2<N>& a) {
  const double x = a.value(), d1 = -1.0 / std::sqrt(1.0 - x * x);
  return Jet2<N>::chain(a, std::acos(x), d1, x * d1 * d1 * d1);
}
template <int N>
Jet2<N> atan(const Jet2<N>& a) {
  const double x = a.value(), d1 = 1.0 / (1.0 + x * x);
  return Jet2<N>::chain(a, std::atan(x), d1, -2.0 * x * d1 * d1);
}
template <int N>
Jet2<N> sinh(const Jet2<N>& a) {
  const double s = std::sinh(a.value());
  return Jet2<N>::chain(a, s, std::cosh(a.value()), s);
}
template <int N>
Jet2<N> cosh(const Jet2<N>& a) {
  const double c = std::cosh(a.value());
  return Jet2<N>::chain(a, c, std::sinh(a.value()), c);
}
template <int N>
Jet2<N> tanh(const Jet2<N>& a) {
  const double t = std::tanh(a.value()), d1 = 1.0 - t * t;
  return Jet2<N>::chain(a, t, d1, -2.0 * t * d1);
}
// |a| with the sign's derivative (as AutoDiffScalar: at 0 the + branch).
template <int N>
Jet2<N> abs(const Jet2<N>& a) {
  return a.value() < 0.0 ? -a : a;
}
template <int N>
Jet2<N> fabs(const Jet2<N>& a) {
  return abs(a);
}
template <int N>
Jet2<N> abs2(const Jet2<N>& a) {
  return a * a;
}
template <int N>
Jet2<N> pow(const Jet2<N>& a, double b) {
  // Three pow calls, not one times powers of x: exact at x = 0 (e.g. b = 1.5).
  const double x = a.value();
  return Jet2<N>::chain(a, std::pow(x, b), b * std::pow(x, b - 1.0), b * (b - 1.0) * std::pow(x, b - 2.0));
}
template <int N>
Jet2<N> pow(double a, const Jet2<N>& b) {
  const double la = std::log(a), p = std::pow(a, b.value());
  return Jet2<N>::chain(b, p, p * la, p * la * la);
}
template <int N>
Jet2<N> pow(const Jet2<N>& a, const Jet2<N>& b) {
  // a^b = exp(b log a): ψ_a = b a^(b−1), ψ_b = a^b log a, …
  const double x = a.value(), y = b.value(), p = std::pow(x, y), l = std::log(x);
  return Jet2<N>::chain(a, b, p, y * p / x, p * l, y * (y - 1.0) * p / (x * x), p * (1.0 + y * l) / x, p * l * l);
}
template <int N>
Jet2<N> atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double a = y.value(), b = x.value(), r2 = a * a + b * b, i2 = 1.0 / r2, i4 = i2 * i2;
  // ψ = atan2(y, x): ψ_y = x/r², ψ_x = −y/r², ψ_yy = −2xy/r⁴, ψ_yx = (y² − x²)/r⁴, ψ_xx = 2xy/r⁴.
  return Jet2<N>::chain(y, x, std::atan2(a, b), b * i2, -a * i2, -2.0 * a * b * i4, (a * a - b * b) * i4,
                        2.0 * a * b * i4);
}
template <int N>
Jet2<N> atan2(const Jet2<N>& y, double x) {
  return atan2(y, Jet2<N>(x));
}
template <int N>
Jet2<N> atan2(double y, const Jet2<N>& x) {
  return atan2(Jet2<N>(y), x);
}
template <int N>
Jet2<N> hypot(const Jet2<N>& a, const Jet2<N>& b) {
  return sqrt(a * a + b * b);
}
template <int N>
bool isfinite(const Jet2<N>& a) {
  return std::isfinite(a.value());
}
template <int N>
bool isnan(const Jet2<N>& a) {
  return std::isnan(a.value());
}
template <int N>
bool isinf(const Jet2<N>& a) {
  return std::isinf(a.value());
}

}  // namespace libopt

namespace Eigen {

// Eigen matrices of Jet2: a real, signed, non-integer scalar.
template <int N>
struct NumTraits<libopt::Jet2<N>> : GenericNumTraits<double> {
  using Real = libopt::Jet2<N>;
  using NonInteger = libopt::Jet2<N>;
  using Nested = libopt::Jet2<N>;
  using Literal = libopt::Jet2<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * (N + 1) / 2,
    AddCost = ReadCost,
    MulCost = 3 * ReadCost,
  };
  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};

// Expressions mixing Jet2 and double matrices yield Jet2.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<libopt::Jet2<N>, double, BinaryOp> {
  using ReturnType = libopt::Jet2<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, libopt::Jet2<N>, BinaryOp> {
  using ReturnType = libopt::Jet2<N>;
};

}  // namespace Eigen
