#include "idealised_staging.h"

#include <cmath>

#include <unsupported/Eigen/AutoDiff>

#include "libopt/problems/stage_mass/rocket_equation.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/solvers/nlopt_minimize.h"

namespace vls_ascent {

using libopt::vls::Configuration;

namespace {

// m_f(p) of the idealised design, for any scalar type (values, AD).
template <class T>
T final_mass(const Configuration& c, const std::vector<T>& p, double delta_v_mps) {
  using std::exp;
  const size_t S = c.stages.size();
  std::vector<double> ve;
  std::vector<T> structure, propellant;
  T last = T(c.mission.liftoff_mass_kg - c.mission.reference_dry_mass_kg);
  for (size_t j = 0; j + 1 < S; ++j) {
    const libopt::vls::Stage& s = c.stages[j];
    ve.push_back(s.exhaust_velocity_mps());
    propellant.push_back(p[j]);
    structure.push_back(T(s.dropped_mass_kg / s.propellant_kg) * p[j]);
    last = last - propellant.back() - structure.back();
  }
  // Everything above stage S−1: the last stage (propellant `last`) and the dry mass.
  const T above = last + c.mission.reference_dry_mass_kg;
  const T dv_lower = libopt::stage_mass::delta_v_from_masses(ve, above, structure, propellant);
  return above * exp(-(T(delta_v_mps) - dv_lower) / c.stages.back().exhaust_velocity_mps());
}

}  // namespace

double ideal_delta_v(const Configuration& c, const std::vector<double>& p, double final_mass_kg) {
  const size_t S = c.stages.size();
  std::vector<double> ve, structure, propellant;
  double last = c.mission.liftoff_mass_kg - c.mission.reference_dry_mass_kg;
  for (size_t j = 0; j + 1 < S; ++j) {
    const libopt::vls::Stage& s = c.stages[j];
    ve.push_back(s.exhaust_velocity_mps());
    propellant.push_back(p[j]);
    structure.push_back(s.dropped_mass_kg / s.propellant_kg * p[j]);
    last -= propellant.back() + structure.back();
  }
  const double above = last + c.mission.reference_dry_mass_kg;
  return libopt::stage_mass::delta_v_from_masses(ve, above, structure, propellant) +
         c.stages.back().exhaust_velocity_mps() * std::log(above / final_mass_kg);
}

double idealised_final_mass(const Configuration& c, const std::vector<double>& p, double delta_v_mps) {
  return final_mass(c, p, delta_v_mps);
}

IdealisedStaging idealised_staging(const Configuration& c, double delta_v_mps, double bound_fraction) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const int n = static_cast<int>(c.stages.size()) - 1;
  Eigen::VectorXd nominal(n), lower(n), upper(n);
  for (int j = 0; j < n; ++j) {
    nominal(j) = c.stages[j].propellant_kg;
    lower(j) = (1.0 - bound_fraction) * nominal(j);
    upper(j) = (1.0 + bound_fraction) * nominal(j);
  }
  // In x = p / nominal (order one); the objective −m_f / m_dry.
  auto mass = [&](const Eigen::VectorXd& x, Eigen::VectorXd* gradient) {
    std::vector<AD> p(n);
    for (int j = 0; j < n; ++j) p[j] = AD(x(j) * nominal(j), Eigen::VectorXd::Unit(n, j) * nominal(j));
    const AD m = final_mass(c, p, delta_v_mps);
    if (gradient) *gradient = m.derivatives();
    return m.value();
  };
  const double dry = c.mission.reference_dry_mass_kg;
  libopt::NloptProblem problem;
  problem.objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    const double m = mass(x, g);
    if (g) *g = -*g / dry;
    return -m / dry;
  };
  // Stage S burns no more than it has: m_f ≥ m_dry.
  problem.inequalities.push_back({"last_stage_propellant", [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
                                    const double m = mass(x, g);
                                    if (g) *g = -*g / dry;
                                    return 1.0 - m / dry;
                                  }});
  problem.lower = lower.cwiseQuotient(nominal);
  problem.upper = upper.cwiseQuotient(nominal);
  const libopt::NloptResult r = libopt::nlopt_minimize(problem, Eigen::VectorXd::Ones(n));
  IdealisedStaging out;
  out.status = r.summary.status;
  out.message = r.summary.brief_report();
  for (int j = 0; j < n; ++j) out.propellant_kg.push_back(r.x(j) * nominal(j));
  out.final_mass_kg = idealised_final_mass(c, out.propellant_kg, delta_v_mps);
  out.margin_kg = out.final_mass_kg - dry;
  return out;
}

}  // namespace vls_ascent
