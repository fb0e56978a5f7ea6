#pragma once
// Aerodynamic coefficients of VLS stages 1 and 2 as functions of Mach:
// the thesis' smooth fits (eq. 2.51–2.56, the default: the indirect path
// differentiates them twice) or monotone PCHIP interpolation of the wind-
// tunnel tables (Tables 2.1, 2.2; C¹ only).
#include <array>
#include <cmath>

#include "libopt/autodiff.h"

namespace libopt::vls {

enum class AeroModel { kThesisFits, kPchipTables };

// Table 2.1/2.2 Mach points and coefficients.
inline constexpr int kTablePoints = 13;
extern const std::array<double, kTablePoints> kTableMach;
extern const std::array<double, kTablePoints> kTableCA1, kTableCA2, kTableCN1, kTableCN2;

namespace internal {

// s(z) = 1/(e^z + 1), in the form that cannot overflow: for z > 0 as
// e^−z/(1 + e^−z). Both forms are the same function, so the branch on the
// value leaves every derivative intact (e^z overflowing for large z made
// the second derivatives inf/inf = NaN high up, where Mach is large).
template <class T>
T fermi(const T& z) {
  using std::exp;
  if (value_of(z) > 0.0) {
    const T e = exp(-z);
    return e / (1.0 + e);
  }
  return 1.0 / (exp(z) + 1.0);
}

// PCHIP slopes (Fritsch–Carlson) of a table, computed once.
std::array<double, kTablePoints> pchip_slopes(const std::array<double, kTablePoints>& y);

template <class T>
T pchip(const std::array<double, kTablePoints>& y, const std::array<double, kTablePoints>& d,
        const T& M) {
  const double m = value_of(M);
  int i = 0;
  while (i < kTablePoints - 2 && m > kTableMach[i + 1]) ++i;
  const double h = kTableMach[i + 1] - kTableMach[i];
  // Beyond the table: constant extension (the tables are flat at both ends).
  if (m <= kTableMach[0]) return T(y[0]) + 0.0 * M;
  if (m >= kTableMach[kTablePoints - 1]) return T(y[kTablePoints - 1]) + 0.0 * M;
  const T s = (M - kTableMach[i]) / h;
  const T s2 = s * s, s3 = s2 * s;
  return (2.0 * s3 - 3.0 * s2 + 1.0) * y[i] + (s3 - 2.0 * s2 + s) * (h * d[i]) +
         (-2.0 * s3 + 3.0 * s2) * y[i + 1] + (s3 - s2) * (h * d[i + 1]);
}

const std::array<double, kTablePoints>& slopes_CA1();
const std::array<double, kTablePoints>& slopes_CA2();
const std::array<double, kTablePoints>& slopes_CN1();
const std::array<double, kTablePoints>& slopes_CN2();

template <class T>
void aero_coefficients_of(int stage, AeroModel model, const T& M, T& CA, T& CN) {
  if (model == AeroModel::kPchipTables) {
    if (stage == 1) {
      CA = internal::pchip<T>(kTableCA1, internal::slopes_CA1(), M);
      CN = internal::pchip<T>(kTableCN1, internal::slopes_CN1(), M);
    } else {
      CA = internal::pchip<T>(kTableCA2, internal::slopes_CA2(), M);
      CN = internal::pchip<T>(kTableCN2, internal::slopes_CN2(), M);
    }
    return;
  }
  const T M2 = M * M, M3 = M2 * M, M4 = M3 * M, M5 = M4 * M, M6 = M5 * M, M7 = M6 * M,
          M8 = M7 * M;
  if (stage == 1) {
    CA = 2.1469 - 0.129858 * (fermi<T>(12.4986 * M - 4.27165) - fermi<T>(32.6071 - 6.37516 * M)) -
         3.34923 * (fermi<T>(13.0486 * M - 12.0308) - fermi<T>(1.6902 * M - 3.43658));
    CN = 21.4083 - 3.21668 * (fermi<T>(3.488 * M + 0.716071) - fermi<T>(4.07053 * M - 8.80879)) +
         (-715.63 * M8 + 1134.45 * M7 + 295.775 * M6 - 1385.45 * M5 + 831.049 * M4 -
          160.278 * M3) * fermi<T>(16.8336 * M - 15.1732) +
         3.04637 * fermi<T>(5.41168 * M - 18.8202);
  } else {
    CA = 0.946429 - 0.335705 * (fermi<T>(6.94463 - 1.88501 * M) - fermi<T>(12.2643 - 6.08152 * M)) -
         0.506117 * (fermi<T>(0.821881 * M - 5.09511) - fermi<T>(5.20104 * M - 11.1885));
    CN = 3.33503 - 0.196837 * (fermi<T>(30.0874 * M - 17.5606) - fermi<T>(23.362 * M + 14.8896)) +
         (5.49298 * M8 - 34.3906 * M7 + 75.9354 * M6 - 65.8781 * M5 + 18.0432 * M4 -
          0.195489 * M3) * fermi<T>(3.77482 * M - 2.59018) +
         1.13384 * fermi<T>(30.9662 - 30.4709 * M);
  }
}

}  // namespace internal

// Axial (C_A) and normal-force-slope (C_N, per radian) coefficients of
// stage `stage` (1 or 2) at Mach M. Functions of M alone: in AD types each
// is evaluated through libopt::univariate.
template <class T>
void aero_coefficients(int stage, AeroModel model, const T& M, T& CA, T& CN) {
  univariate(
      M, [&](const auto& m, auto& ca, auto& cn) { internal::aero_coefficients_of(stage, model, m, ca, cn); },
      CA, CN);
}

struct FitDeviation {
  double max_abs[4];   // C_A1, C_A2, C_N1, C_N2: max |fit − table| at the table points
  double mach_at[4];   // where
};
// How far the thesis' fits deviate from the tables at the table points.
FitDeviation fit_deviation();

}  // namespace libopt::vls
