#include "libopt/problems/vls/vehicle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace libopt::vls {
namespace {

Stage solid(const std::string& name, double propellant, double burn_time, double exhaust_velocity,
            double dropped, int aero) {
  Stage s;
  s.name = name;
  s.propellant_kg = propellant;
  s.mass_flow_kgps = propellant / burn_time;
  s.thrust_n = exhaust_velocity * s.mass_flow_kgps;
  s.dropped_mass_kg = dropped;
  s.aero_set = aero;
  return s;
}

std::vector<Stage> nominal_three_stages() {
  return {solid("stage 1", 28888, 63, 2550, 5922, 1), solid("stage 2", 7184, 62, 2716, 1664, 2),
          solid("stage 3", 4452, 58, 2696, 0, 0)};
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

std::vector<std::string> configuration_names() { return {"thesis", "nominal-3stage", "vls-4stage"}; }

Configuration named_configuration(const std::string& name) {
  Configuration c;
  c.name = name;
  c.stages = nominal_three_stages();
  if (name == "thesis") {
    // The setting of the thesis' results: an effective stage-3 mass flow of
    // 20 kg/s at the nominal thrust (docs/vls-ascent.md).
    c.stages[2].mass_flow_kgps = 20.0;
    c.stages[2].thrust_n = 2696.0 * 4452.0 / 58.0;  // 206.94 kN
  } else if (name == "nominal-3stage") {
    // The nominal data as they are.
  } else if (name == "vls-4stage") {
    c.stages[2].dropped_mass_kg = 1219.0;
    c.stages.push_back(solid("stage 4", 835, 72, 2762, 0, 0));
    c.mission.objective = Objective::kMaximumFinalMass;
    c.mission.coast_before_last_stage = true;
    c.mission.reference_dry_mass_kg = 427.0;
  } else {
    throw std::invalid_argument("unknown configuration '" + name +
                                "'; choose thesis, nominal-3stage or vls-4stage");
  }
  return c;
}

void validate(const Configuration& c) {
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("vls configuration '" + c.name + "': " + what);
  };
  require(c.stages.size() >= 1, "needs at least one stage");
  double mass = c.mission.liftoff_mass_kg;
  require(std::isfinite(mass) && mass > 0, "liftoff_mass_kg must be positive");
  for (const Stage& s : c.stages) {
    require(std::isfinite(s.propellant_kg) && s.propellant_kg > 0, s.name + ": propellant must be positive");
    require(std::isfinite(s.mass_flow_kgps) && s.mass_flow_kgps > 0, s.name + ": mass flow must be positive");
    require(std::isfinite(s.thrust_n) && s.thrust_n > 0, s.name + ": thrust must be positive");
    require(std::isfinite(s.dropped_mass_kg) && s.dropped_mass_kg >= 0, s.name + ": dropped mass must be non-negative");
    require(s.aero_set >= 0 && s.aero_set <= 2, s.name + ": aero_set must be 0, 1 or 2");
    mass -= s.propellant_kg + s.dropped_mass_kg;
    require(mass > 0, "the stages weigh more than the lift-off mass (nothing left after " + s.name + ")");
  }
  const Environment& e = c.environment;
  require(e.mu > 0 && std::isfinite(e.mu), "mu must be positive");
  require(e.earth_radius_m > 0, "earth_radius_m must be positive");
  require(std::isfinite(e.omega_e), "omega_e must be finite");
  require(std::abs(e.latitude_deg) <= 90, "latitude_deg must lie in [-90, 90]");
  require(e.reference_area_m2 >= 0, "reference_area_m2 must be non-negative");
  const Mission& m = c.mission;
  require(m.initial_radius_m > 0, "initial_radius_m must be positive");
  // Cross-field: a start below the surface or a dry mass the vehicle cannot
  // carry is a mistake in the input, not a problem for the solver.
  require(m.initial_radius_m >= e.earth_radius_m,
          "mission.initial_radius_m (" + number(m.initial_radius_m) +
              " m) lies below environment.earth_radius_m (" + number(e.earth_radius_m) +
              " m): the launch pad must be on or above the surface");
  // The last stage reaches orbit with its structure: only earlier ones drop theirs.
  const double burnout_mass = mass + c.stages.back().dropped_mass_kg;
  require(m.reference_dry_mass_kg <= burnout_mass,
          "mission.reference_dry_mass_kg (" + number(m.reference_dry_mass_kg) +
              " kg) exceeds the " + number(burnout_mass) +
              " kg left when every stage has burned out (mission.liftoff_mass_kg minus the stages' "
              "propellant and the structure dropped before the last): the payload would be negative");
  require(m.target_radius_m > m.initial_radius_m, "target_radius_m must exceed initial_radius_m");
  require(std::isfinite(m.initial_tangential_mps), "initial_tangential_mps must be finite");
  require(m.reference_dry_mass_kg >= 0, "reference_dry_mass_kg must be non-negative");
  require(!m.coast_before_last_stage || c.stages.size() >= 2,
          "a coast before the last stage needs at least two stages");
  require(c.aero_scale >= 0 && c.aero_scale <= 1, "aero_scale must lie in [0, 1]");
}

std::vector<double> burnout_masses(const Configuration& c) {
  std::vector<double> out;
  double mass = c.mission.liftoff_mass_kg;
  for (const Stage& s : c.stages) {
    out.push_back(mass - s.propellant_kg);
    mass -= s.propellant_kg + s.dropped_mass_kg;
  }
  return out;
}

DeltaVBudget delta_v_budget(const Configuration& c) {
  DeltaVBudget b;
  double mass = c.mission.liftoff_mass_kg;
  for (const Stage& s : c.stages) {
    const double dv = s.exhaust_velocity_mps() * std::log(mass / (mass - s.propellant_kg));
    b.per_stage_mps.push_back(dv);
    b.ideal_mps += dv;
    mass -= s.propellant_kg + s.dropped_mass_kg;
  }
  b.required_mps = std::sqrt(c.environment.mu / c.mission.target_radius_m) -
                   c.mission.initial_tangential_mps;
  return b;
}

}  // namespace libopt::vls
