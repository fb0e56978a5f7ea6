#include "libopt/problems/stage_mass/tradeoff.h"

#include <stdexcept>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "format.h"
#include "libopt/problems/stage_mass/rocket_equation.h"

namespace libopt {
namespace stage_mass {
namespace {

void require_valid(const StageMasses& vehicle) {
  const std::string why = stage_masses_error(vehicle);
  if (!why.empty()) throw std::invalid_argument(why);
}

}  // namespace

StageMasses StageMasses::from_initial_final(const std::vector<double>& exhaust_velocity_mps,
                                            const std::vector<double>& initial_mass_kg,
                                            const std::vector<double>& final_mass_kg,
                                            double payload_kg) {
  const std::size_t n = exhaust_velocity_mps.size();
  if (n == 0) throw std::invalid_argument("the vehicle has no stages: give at least one stage");
  if (initial_mass_kg.size() != n || final_mass_kg.size() != n) {
    throw std::invalid_argument(
        "the vehicle has " + std::to_string(n) + " exhaust velocities, " +
        std::to_string(initial_mass_kg.size()) + " initial masses and " +
        std::to_string(final_mass_kg.size()) + " final masses: give one of each per stage");
  }
  StageMasses vehicle;
  vehicle.exhaust_velocity_mps = exhaust_velocity_mps;
  vehicle.payload_kg = payload_kg;
  for (std::size_t k = 0; k < n; ++k) {
    const double above = k + 1 < n ? initial_mass_kg[k + 1] : payload_kg;
    const double mp = initial_mass_kg[k] - final_mass_kg[k];
    const double ms = final_mass_kg[k] - above;
    // Catch inconsistent tables here, where the masses still have names.
    if (!(ms >= 0)) {
      throw std::invalid_argument(
          "stage " + std::to_string(k) + ": final mass " + detail::num(final_mass_kg[k]) +
          " kg is below the " + (k + 1 < n ? "next stage's initial mass " : "payload ") +
          detail::num(above) + " kg; each stage's final mass must include everything above it");
    }
    vehicle.propellant_kg.push_back(mp);
    vehicle.structure_kg.push_back(ms);
  }
  require_valid(vehicle);
  return vehicle;
}

std::vector<double> StageMasses::initial_mass_kg() const {
  return stage_initial_masses(payload_kg, structure_kg, propellant_kg);
}

std::vector<double> StageMasses::final_mass_kg() const {
  std::vector<double> mf = initial_mass_kg();
  for (std::size_t k = 0; k < mf.size(); ++k) mf[k] -= propellant_kg[k];
  return mf;
}

double StageMasses::delta_v_mps() const {
  return delta_v_from_masses(exhaust_velocity_mps, payload_kg, structure_kg, propellant_kg);
}

TradeoffDerivatives tradeoff_closed_form(const StageMasses& vehicle) {
  require_valid(vehicle);
  const std::vector<double> m0 = vehicle.initial_mass_kg();
  const std::vector<double> mf = vehicle.final_mass_kg();
  const std::vector<double>& ve = vehicle.exhaust_velocity_mps;
  const std::size_t n = m0.size();
  // term_i = v_e,i (1/m_0,i − 1/m_f,i), the common building block of (4), (5).
  std::vector<double> term(n);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    term[i] = ve[i] * (1.0 / m0[i] - 1.0 / mf[i]);
    total += term[i];
  }
  TradeoffDerivatives d;
  double below = 0;  // Σ_{i<k} term_i
  for (std::size_t k = 0; k < n; ++k) {
    d.dmL_dmp.push_back(-(ve[k] / m0[k] + below) / total);   // (5)
    below += term[k];
    d.dmL_dms.push_back(-below / total);                      // (4)
  }
  return d;
}

TradeoffDerivatives tradeoff_autodiff(const StageMasses& vehicle) {
  require_valid(vehicle);
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const int n = static_cast<int>(vehicle.stages());
  const int size = 1 + 2 * n;  // (m_L, m_s,0..N, m_p,0..N)
  const AD payload(vehicle.payload_kg, size, 0);
  std::vector<AD> structure, propellant;
  for (int k = 0; k < n; ++k) {
    structure.emplace_back(vehicle.structure_kg[k], size, 1 + k);
    propellant.emplace_back(vehicle.propellant_kg[k], size, 1 + n + k);
  }
  const AD dv = delta_v_from_masses(vehicle.exhaust_velocity_mps, payload, structure, propellant);
  const Eigen::VectorXd& g = dv.derivatives();
  // Implicit-function theorem on Δv(m_L(m), m) = const.
  TradeoffDerivatives d;
  for (int k = 0; k < n; ++k) {
    d.dmL_dms.push_back(-g[1 + k] / g[0]);
    d.dmL_dmp.push_back(-g[1 + n + k] / g[0]);
  }
  return d;
}

}  // namespace stage_mass
}  // namespace libopt
