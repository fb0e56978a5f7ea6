#pragma once
// Maximum apogee of a sounding rocket in vertical flight (Goddard's
// problem), dimensional: states altitude h (m), speed v (m/s), mass m (kg);
// control thrust 0 ≤ T ≤ T_max (N);
//   h' = v,  v' = (T − D)/m − g(h),  m' = −T/c,
//   D = k ρ̂(h) v²,  ρ̂(h) = exp(−h / H_s),  g(h) = g0 (R/(R + h))²,
// from rest at h = 0 with m = m0, to burnout m(t_f) = m_f at a free t_f,
// maximising h(t_f) (stated as min −h(t_f)). The Hamiltonian is affine in
// T: full thrust, then a singular arc where thrust balances drag, then a
// coast to apogee (bang–singular–bang).
//
// Data (Data below): the classic normalised Goddard data of Bryson (1999)
// and Betts (2010) — T_max = 3.5 m0 g0, c = 0.5 √(g0 R), k = 310 m0 / R,
// H_s = R / 500, m_f = 0.6 m0 — made dimensional with R = 6371 km,
// g0 = 9.80665 m/s², m0 = 1000 kg: T_max = 34.3 kN, c = 3952 m/s,
// k = 0.0487 kg/m (ρ0 C_D A / 2 with ρ0 = 1.225 kg/m³: C_D A = 0.079 m²),
// H_s = 12.74 km, 400 kg of propellant.
#include <memory>

#include "libopt/ocp.h"

namespace libopt::sounding_rocket {

struct Data {
  double radius = 6.371e6;     // m
  double g0 = 9.80665;         // m/s²
  double m0 = 1000.0;          // kg
  double mf_ratio = 0.6;       // burnout mass / m0
  double thrust_ratio = 3.5;   // T_max / (m0 g0)
  double exhaust_ratio = 0.5;  // c / √(g0 R)
  double drag_ratio = 310.0;   // k R / m0
  double scale_height_ratio = 500.0;  // R / H_s
  double max_thrust() const;
  double exhaust_speed() const;
  double drag_coefficient() const;  // k (kg/m)
  double scale_height() const;      // m
  double burnout_mass() const;
};

// The statement (phase made with make_switching_phase: singular arcs are
// solved by the multi-arc formulation, libopt/multi_arc.h).
OcpProblem make_problem(const Data& data = {});

}  // namespace libopt::sounding_rocket
