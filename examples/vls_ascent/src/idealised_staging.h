#pragma once
// The idealised staging design of the VLS free-staging problem: the same
// three propellant masses p1..p3 (same bounds, structure ε_i p_i, fixed
// lift-off mass, stage 4 with the remainder p4 = m_0 − m_dry − Σ(1 + ε_i) p_i)
// chosen by the ideal rocket equation of the stage-mass module
// (libopt::stage_mass::delta_v_from_masses, same exhaust velocities) instead
// of the trajectory: maximise m(t_f) at a given ideal Δv, where stage 4
// burns what the Δv still needs:
//   m_f = (m_dry + p4) exp(−(Δv − Δv_1..3(p)) / c_4),   m_f ≥ m_dry.
// Δv is that of the nominal optimal trajectory as flown (losses included),
// so the design is the one a rocket-equation trade study would pick.
#include <string>
#include <vector>

#include "libopt/problems/vls/vehicle.h"
#include "libopt/status.h"

namespace vls_ascent {

struct IdealisedStaging {
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  std::vector<double> propellant_kg;  // p1..p3
  double final_mass_kg = 0.0;         // predicted by the rocket equation
  double margin_kg = 0.0;             // final_mass_kg − reference dry mass
};

// Δv = Σ c_i ln(m_0,i / m_f,i) of stages 1..S at propellant masses `p` of
// the stages before the last, stage S burning to `final_mass_kg`.
double ideal_delta_v(const libopt::vls::Configuration& c, const std::vector<double>& p, double final_mass_kg);
// m(t_f) the rocket equation predicts at `p` for ideal Δv `delta_v_mps`.
double idealised_final_mass(const libopt::vls::Configuration& c, const std::vector<double>& p, double delta_v_mps);

// The best p within ±bound_fraction of nominal (NLopt SLSQP, exact gradients).
IdealisedStaging idealised_staging(const libopt::vls::Configuration& c, double delta_v_mps,
                                   double bound_fraction);

}  // namespace vls_ascent
