#pragma once
// Atmosphere of the VLS thesis (eq. 2.61–2.62), altitude h in km, written
// as templates so that the indirect path can differentiate them twice.
// Both are functions of h alone: in AD types they are evaluated through
// libopt::univariate (one-variable expansions, composed once).
#include <cmath>

#include "libopt/autodiff.h"

namespace libopt::vls {

namespace internal {

template <class T>
T air_density_of(const T& h_km) {
  using std::exp;
  constexpr double k1 = 1.02280550, k2 = 1.21226930e-1, k3 = -3.48643241e-2,
                   k4 = 3.50991865e-3, k5 = -8.33000533e-5, k6 = 1.15219733e-6;
  const T phi = k1 * exp(-(h_km * (k3 + h_km * (k4 + h_km * (k5 + h_km * k6)))));
  return 1.225 * exp(-(k1 + k2 * h_km - phi));
}

template <class T>
T speed_of_sound_of(const T& h_km) {
  constexpr double A[7] = {340.0,         -7.59813873,    4.41739218e-1, -1.12391220e-2,
                           1.70917283e-4, -1.59888891e-6, 6.51961005e-9};
  T v = T(A[6]);
  for (int i = 5; i >= 0; --i) v = v * h_km + A[i];
  return v;
}

}  // namespace internal

// Air density (kg/m³), eq. 2.62.
template <class T>
T air_density(const T& h_km) {
  return univariate(h_km, [](const auto& h) { return internal::air_density_of(h); });
}

// Speed of sound (m/s), eq. 2.61: a sixth-degree polynomial in h (km).
template <class T>
T speed_of_sound(const T& h_km) {
  return univariate(h_km, [](const auto& h) { return internal::speed_of_sound_of(h); });
}

}  // namespace libopt::vls
