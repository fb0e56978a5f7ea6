#include "libopt/problems/vls/aerodynamics.h"

#include <cmath>

namespace libopt::vls {

const std::array<double, kTablePoints> kTableMach = {0.0, 0.5, 0.7, 0.9, 1.1, 1.5, 2.0,
                                                     2.5, 3.0, 3.5, 4.0, 4.5, 5.0};
const std::array<double, kTablePoints> kTableCA1 = {1.90, 1.90, 2.04, 3.07, 4.77, 4.55, 3.79,
                                                    3.24, 2.69, 2.45, 2.20, 2.20, 2.20};
const std::array<double, kTablePoints> kTableCA2 = {0.95, 0.95, 0.95, 0.95, 0.95, 0.95, 0.95,
                                                    0.82, 0.74, 0.69, 0.63, 0.60, 0.60};
const std::array<double, kTablePoints> kTableCN1 = {26.70, 26.70, 26.18, 28.60, 26.64,
                                                    27.40, 26.59, 25.04, 24.38, 22.92,
                                                    21.45, 21.45, 21.45};
const std::array<double, kTablePoints> kTableCN2 = {3.15, 3.15, 3.17, 3.01, 4.25, 4.86, 4.78,
                                                    4.68, 4.71, 4.74, 4.64, 4.53, 4.53};

namespace internal {

std::array<double, kTablePoints> pchip_slopes(const std::array<double, kTablePoints>& y) {
  // Fritsch–Carlson monotone slopes (as MATLAB's pchip): harmonic means of
  // neighbouring secants where they agree in sign, zero at extrema.
  std::array<double, kTablePoints> d{}, delta{}, h{};
  for (int i = 0; i + 1 < kTablePoints; ++i) {
    h[i] = kTableMach[i + 1] - kTableMach[i];
    delta[i] = (y[i + 1] - y[i]) / h[i];
  }
  for (int i = 1; i + 1 < kTablePoints; ++i) {
    if (delta[i - 1] * delta[i] <= 0) {
      d[i] = 0.0;
    } else {
      const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
      d[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
  }
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double d = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (d * d0 <= 0) return 0.0;
    if (d0 * d1 <= 0 && std::abs(d) > std::abs(3 * d0)) return 3 * d0;
    return d;
  };
  const int n = kTablePoints;
  d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

const std::array<double, kTablePoints>& slopes_CA1() {
  static const auto d = pchip_slopes(kTableCA1);
  return d;
}
const std::array<double, kTablePoints>& slopes_CA2() {
  static const auto d = pchip_slopes(kTableCA2);
  return d;
}
const std::array<double, kTablePoints>& slopes_CN1() {
  static const auto d = pchip_slopes(kTableCN1);
  return d;
}
const std::array<double, kTablePoints>& slopes_CN2() {
  static const auto d = pchip_slopes(kTableCN2);
  return d;
}

}  // namespace internal

FitDeviation fit_deviation() {
  FitDeviation out{};
  const std::array<double, kTablePoints>* tables[4] = {&kTableCA1, &kTableCA2, &kTableCN1,
                                                       &kTableCN2};
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < kTablePoints; ++i) {
      double CA, CN;
      aero_coefficients(c % 2 == 0 ? 1 : 2, AeroModel::kThesisFits, kTableMach[i], CA, CN);
      const double fit = c < 2 ? CA : CN;
      const double dev = std::abs(fit - (*tables[c])[i]);
      if (dev > out.max_abs[c]) {
        out.max_abs[c] = dev;
        out.mach_at[c] = kTableMach[i];
      }
    }
  }
  return out;
}

}  // namespace libopt::vls
