#include "libopt/problems/vls/ascent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace libopt::vls {

PhaseLayout phase_layout(const Configuration& c) {
  PhaseLayout layout;
  const int n = static_cast<int>(c.stages.size());
  for (int i = 0; i < n; ++i) {
    if (i == n - 1 && c.mission.coast_before_last_stage) {
      layout.coast_phase = layout.num_phases();
      layout.stage_of_phase.push_back(-1);
    }
    layout.stage_of_phase.push_back(i);
  }
  return layout;
}

OcpProblem make_problem(const Configuration& c, const AscentOptions& options) {
  validate(c);
  if (std::isnan(options.minimum_altitude_m) || options.minimum_altitude_m == std::numeric_limits<double>::infinity())
    throw std::invalid_argument("minimum_altitude_m must be finite (or -infinity for no bound)");
  const PhaseLayout layout = phase_layout(c);
  const bool min_time = c.mission.objective == Objective::kMinimumTime;
  const std::vector<double> burnout = burnout_masses(c);
  OcpProblem ocp;
  // The aerodynamic forces' scale: a homotopy a solve strategy may follow
  // from the vacuum problem (easily reached from a cold start).
  ocp.add_parameter(ParameterSpec::homotopy("aero_scale", c.aero_scale, 0.0));
  const int S = static_cast<int>(c.stages.size());
  std::vector<double> structure_ratio;
  if (options.free_staging) {
    if (S < 2) throw std::invalid_argument("free staging needs at least two stages");
    if (c.stages.back().dropped_mass_kg != 0.0)
      throw std::invalid_argument("free staging: the last stage must drop no structure (its propellant is what "
                                  "the lift-off mass leaves above reference_dry_mass_kg)");
    if (!(options.staging_bound_fraction > 0.0 && options.staging_bound_fraction < 1.0))
      throw std::invalid_argument("free staging: staging_bound_fraction must lie in (0, 1)");
    for (int j = 0; j + 1 < S; ++j) {
      const Stage& s = c.stages[j];
      structure_ratio.push_back(s.dropped_mass_kg / s.propellant_kg);
      const double f = options.staging_bound_fraction;
      ocp.add_parameter(ParameterSpec::free("p" + std::to_string(j + 1) + "_kg", s.propellant_kg,
                                            (1.0 - f) * s.propellant_kg, (1.0 + f) * s.propellant_kg,
                                            s.propellant_kg));
    }
  }
  ocp.set_time_scale(100.0);
  ocp.set_cost_scale(min_time ? 100.0 : 1000.0);
  Eigen::VectorXd state_scale(5);
  state_scale << 1e6, 1.0, 1e3, 1e3, 1e4;
  for (int k = 0; k < layout.num_phases(); ++k) {
    const int si = layout.stage_of_phase[k];
    AscentPhase phase;
    phase.env = c.environment;
    phase.minimum_time = min_time;
    PhaseOptions po;
    po.state_names = {"r", "sigma", "u", "v", "m"};
    po.state_scale = state_scale;
    if (si < 0) {
      phase.powered = false;
      po.name = "coast";
    } else {
      const Stage& s = c.stages[si];
      phase.thrust = s.thrust_n;
      phase.mass_flow = s.mass_flow_kgps;
      phase.aero_set = s.aero_set;
      phase.aero_scale = c.aero_scale;
      phase.max_dynamic_pressure = options.max_dynamic_pressure_pa;
      po.name = s.name;
      po.state_lower = Eigen::VectorXd::Constant(5, -std::numeric_limits<double>::infinity());
      po.state_lower(4) = burnout[si];  // the propellant it has
      if (options.free_staging && si + 1 < S) {
        // Propellant p(1 + si) burnt in the nominal time; the burnout event
        // holds the mass (which then depends on p: no constant bound).
        phase.propellant_parameter = 1 + si;
        phase.burn_time_s = s.burn_time_s();
        phase.exhaust_velocity = s.exhaust_velocity_mps();
        po.state_lower(4) = -std::numeric_limits<double>::infinity();
      } else if (options.free_staging) {
        po.state_lower(4) = c.mission.reference_dry_mass_kg;
      }
      po.control_names = {"beta"};
      po.angle_controls = {true};
    }
    // A coast stays above the surface: without the bound the direct path
    // can end in a worse local optimum whose long ballistic arc passes
    // through the Earth (vls-4stage from its cold start: a 2344 s coast
    // down to r = 1806 km, m_f = 471.2 kg against 485.07 kg). Inactive at
    // the optimum; the indirect path leaves it to verification.
    const double minimum_altitude =
        si < 0 ? std::max(options.minimum_altitude_m, 0.0) : options.minimum_altitude_m;
    if (k > 0 && minimum_altitude > -std::numeric_limits<double>::infinity()) {
      if (po.state_lower.size() == 0) po.state_lower = Eigen::VectorXd::Constant(5, -std::numeric_limits<double>::infinity());
      po.state_lower(0) = c.environment.earth_radius_m + minimum_altitude;
    }
    ocp.add_phase(make_phase(phase), po);
  }
  // Events.
  LaunchState launch;
  launch.x0 << c.mission.initial_radius_m, 0.0, 0.0, c.mission.initial_tangential_mps,
      c.mission.liftoff_mass_kg;
  EventOptions eo;
  eo.name = "lift-off";
  eo.constraint_scale = state_scale;
  ocp.set_event(0, make_event(launch), EventTime::fixed(0.0), eo);
  double t = 0.0;
  for (int k = 0; k + 1 < layout.num_phases(); ++k) {
    const int si = layout.stage_of_phase[k];
    EventOptions ev;
    if (si < 0) {
      t += options.coast_guess_s;
      ev.name = "ignition of " + c.stages[layout.stage_of_phase[k + 1]].name;
      ev.constraint_scale = state_scale;
      ocp.set_event(k + 1, make_event(Ignition{}), EventTime::free_time(t, 0.0, 1e5), ev);
    } else {
      const Stage& s = c.stages[si];
      t += s.burn_time_s();
      ev.name = "burnout of " + s.name;
      ev.constraint_scale.resize(6);
      ev.constraint_scale << 1e6, 1.0, 1e3, 1e3, 1e4, 1e4;
      if (options.free_staging)
        ocp.set_event(k + 1, make_event(StagingBurnout{c.mission.liftoff_mass_kg, structure_ratio, si}),
                      EventTime::free_time(t, 0.0, 1e5), ev);
      else
        ocp.set_event(k + 1, make_event(Burnout{burnout[si], s.dropped_mass_kg}),
                      EventTime::free_time(t, 0.0, 1e5), ev);
    }
  }
  const Stage& last = c.stages.back();
  EventOptions fe;
  fe.name = "orbit insertion";
  fe.constraint_scale = Eigen::Vector3d(1e6, 1e3, 1e3);
  ocp.set_event(layout.num_phases(),
                make_event(TargetOrbit{c.mission.target_radius_m, c.environment.mu, !min_time}),
                EventTime::free_time(t + 0.9 * last.burn_time_s(), 0.0, 1e5), fe);
  return ocp;
}

}  // namespace libopt::vls

namespace libopt::vls {

StagingDesign staging_design(const Configuration& c, const std::vector<double>& p) {
  const size_t S = c.stages.size();
  if (S < 2 || p.size() + 1 != S)
    throw std::invalid_argument("staging_design: one propellant mass per stage before the last expected");
  StagingDesign d;
  double left = c.mission.liftoff_mass_kg - c.mission.reference_dry_mass_kg;
  for (size_t j = 0; j + 1 < S; ++j) {
    const Stage& s = c.stages[j];
    d.propellant_kg.push_back(p[j]);
    d.structure_kg.push_back(s.dropped_mass_kg / s.propellant_kg * p[j]);
    left -= p[j] + d.structure_kg.back();
  }
  d.propellant_kg.push_back(left);
  d.structure_kg.push_back(0.0);
  return d;
}

}  // namespace libopt::vls
