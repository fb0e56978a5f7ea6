#pragma once
// The ideal rocket equation, written once as templates over the scalar type
// so that the same code gives values (double) and exact derivatives
// (Eigen::AutoDiffScalar). Stages are numbered from the bottom: index 0 burns
// first (it may stand for parallel boosters, lecture §2), the last index
// carries the payload.
//
//   m_0,k = m_L + m_p,k + m_s,k + Σ_{n>k} (m_s,n + m_p,n)     m_f,k = m_0,k − m_p,k   (2–3)
//   Δv    = Σ_k v_e,k ln(m_0,k / m_f,k)                                            (1)
//
// In payload ratios λ_k = m_0,k+1 / m_0,k and structural ratios
// σ_k = m_s,k / (m_s,k + m_p,k) the stage mass ratio is
//   m_f,k / m_0,k = σ_k + (1 − σ_k) λ_k,
// which turns (1) into Δv = −Σ_k v_e,k ln(σ_k + (1 − σ_k) λ_k)                   (44)

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace libopt {
namespace stage_mass {

// Δv of one stage burning from mass m_0 down to m_f = r·m_0.
template <typename T>
T stage_delta_v(double exhaust_velocity, const T& final_to_initial_mass) {
  using std::log;
  return -exhaust_velocity * log(final_to_initial_mass);
}

// m_f,k / m_0,k of a stage with structural ratio σ and payload ratio λ.
template <typename T>
T final_to_initial_mass(double structural_ratio, const T& payload_ratio) {
  return structural_ratio + (1.0 - structural_ratio) * payload_ratio;
}

// Initial mass m_0,k of every stage (eq. 2) from payload and stage masses.
template <typename T>
std::vector<T> stage_initial_masses(const T& payload, const std::vector<T>& structure,
                                    const std::vector<T>& propellant) {
  std::vector<T> m0(structure.size());
  T above = payload;
  for (std::size_t k = structure.size(); k-- > 0;) {
    m0[k] = above + structure[k] + propellant[k];
    above = m0[k];
  }
  return m0;
}

// Δv of the vehicle (eq. 1) in the units of `exhaust_velocity`.
template <typename T>
T delta_v_from_masses(const std::vector<double>& exhaust_velocity, const T& payload,
                      const std::vector<T>& structure, const std::vector<T>& propellant) {
  const std::vector<T> m0 = stage_initial_masses(payload, structure, propellant);
  T dv = T(0.0);
  for (std::size_t k = 0; k < m0.size(); ++k) {
    const T mf = m0[k] - propellant[k];
    dv += stage_delta_v(exhaust_velocity[k], T(mf / m0[k]));
  }
  return dv;
}

// Δv of the vehicle (eq. 44) from payload ratios.
template <typename Vector>
auto delta_v_from_ratios(const std::vector<double>& exhaust_velocity,
                         const std::vector<double>& structural_ratio, const Vector& lambda) {
  using T = typename std::decay<decltype(lambda[0])>::type;
  T dv = T(0.0);
  for (std::size_t k = 0; k < exhaust_velocity.size(); ++k) {
    dv += stage_delta_v(exhaust_velocity[k],
                        T(final_to_initial_mass(structural_ratio[k], T(lambda[k]))));
  }
  return dv;
}

// Total payload ratio λ_T = Π λ_k = m_L / m_0,0 (eq. 48).
template <typename Vector>
auto total_payload_ratio(const Vector& lambda, std::size_t size) {
  using T = typename std::decay<decltype(lambda[0])>::type;
  T product = T(1.0);
  for (std::size_t k = 0; k < size; ++k) product *= lambda[k];
  return product;
}

}  // namespace stage_mass
}  // namespace libopt
