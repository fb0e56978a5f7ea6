#pragma once
// Mission trade-off parameters (lecture §2, Tewari Example 8.4): how much
// payload m_L a vehicle gains or loses per kilogram of structure m_s,k or
// propellant m_p,k added to stage k while the ideal Δv stays fixed.
//
// Two independent computations of the same derivatives:
//  - closed forms (eq. 4, 5) from the stage initial and final masses;
//  - automatic differentiation of the rocket equation Δv(m_L, m_s, m_p) with
//    m_L solved to hold Δv fixed (implicit-function theorem):
//        dm_L/dm = −(∂Δv/∂m) / (∂Δv/∂m_L).
//
// Invalid vehicles (no stages, sizes that differ, non-finite or non-positive
// values) throw std::invalid_argument with a message saying what to change.

#include <string>
#include <vector>

namespace libopt {
namespace stage_mass {

// A vehicle described by its masses. Index 0 is the bottom stage (stage 0 of
// a vehicle with boosters); the last index carries the payload.
struct StageMasses {
  std::vector<double> exhaust_velocity_mps;  // v_e,k
  std::vector<double> structure_kg;          // m_s,k
  std::vector<double> propellant_kg;         // m_p,k
  double payload_kg = 0;                     // m_L

  // From the stage initial and final masses of a table such as Table 1:
  // m_p,k = m_0,k − m_f,k, m_s,k = m_f,k − m_0,k+1 (m_L above the top stage).
  static StageMasses from_initial_final(const std::vector<double>& exhaust_velocity_mps,
                                        const std::vector<double>& initial_mass_kg,
                                        const std::vector<double>& final_mass_kg,
                                        double payload_kg);

  std::size_t stages() const { return exhaust_velocity_mps.size(); }
  std::vector<double> initial_mass_kg() const;  // m_0,k (eq. 2)
  std::vector<double> final_mass_kg() const;    // m_f,k (eq. 3)
  double delta_v_mps() const;                   // eq. 1
};

// Empty if `vehicle` is usable, else what to change.
std::string stage_masses_error(const StageMasses& vehicle);

// ∂m_L/∂m_s,k and ∂m_L/∂m_p,k at constant Δv for every stage k.
struct TradeoffDerivatives {
  std::vector<double> dmL_dms;
  std::vector<double> dmL_dmp;
};

// Closed forms, eq. (4) and (5).
TradeoffDerivatives tradeoff_closed_form(const StageMasses& vehicle);

// Forward-mode AD of eq. (1) over (m_L, m_s, m_p) and the implicit-function
// theorem; shares no code with the closed forms beyond the rocket equation.
TradeoffDerivatives tradeoff_autodiff(const StageMasses& vehicle);

}  // namespace stage_mass
}  // namespace libopt
