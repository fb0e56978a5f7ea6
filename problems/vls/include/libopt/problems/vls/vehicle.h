#pragma once
// The VLS vehicle, its environment and mission (docs/vls-ascent.md), and
// the three named configurations the toolkit ships.
#include <string>
#include <vector>

#include "libopt/problems/vls/aerodynamics.h"

namespace libopt::vls {

struct Stage {
  std::string name;
  double propellant_kg = 0.0;     // burnable propellant
  double mass_flow_kgps = 0.0;    // k_i (constant: solid motor)
  double thrust_n = 0.0;          // T_i (constant)
  double dropped_mass_kg = 0.0;   // structure dropped at burnout (0: kept)
  int aero_set = 0;               // 1 or 2: coefficient set; 0: no aerodynamics
  double burn_time_s() const { return propellant_kg / mass_flow_kgps; }
  double exhaust_velocity_mps() const { return thrust_n / mass_flow_kgps; }
};

enum class Objective { kMinimumTime, kMaximumFinalMass };

struct Environment {
  double mu = 3.986012e14;            // m³/s²
  double earth_radius_m = 6378145.0;  // altitude reference
  double omega_e = 7.292115856e-5;    // rad/s
  double latitude_deg = -2.3;         // launch latitude δ0 (= inclination)
  double reference_area_m2 = 0.7964;
  AeroModel aero_model = AeroModel::kThesisFits;
};

struct Mission {
  double initial_radius_m = 6378145.0;
  double initial_tangential_mps = 463.8318;  // Earth rotation at the pad
  double liftoff_mass_kg = 50591.0;
  double target_radius_m = 7.071e6;
  Objective objective = Objective::kMinimumTime;
  // 4-stage only: unpowered coast of optimised length before the last stage.
  bool coast_before_last_stage = false;
  double reference_dry_mass_kg = 1219.0;     // payload = final mass − this
};

struct Configuration {
  std::string name;
  std::vector<Stage> stages;  // burn in order; the last burns until orbit
  Environment environment;
  Mission mission;
  // Scale of the aerodynamic forces (1: the model; continuation starts lower).
  double aero_scale = 1.0;
};

// "thesis" (default), "nominal-3stage" or "vls-4stage"; throws
// std::invalid_argument for another name.
Configuration named_configuration(const std::string& name);
std::vector<std::string> configuration_names();

// Throws std::invalid_argument naming the offending value.
void validate(const Configuration& c);

// Ideal Δv of the stages (rocket equation, vacuum) and what the target
// orbit needs before losses: circular speed minus the Earth-rotation
// speed at the pad.
struct DeltaVBudget {
  double ideal_mps = 0.0;
  std::vector<double> per_stage_mps;
  double required_mps = 0.0;  // circular speed at the target − initial v
  bool sufficient() const { return ideal_mps > required_mps; }
};
DeltaVBudget delta_v_budget(const Configuration& c);

// Mass just before each stage's burnout (kg), in order.
std::vector<double> burnout_masses(const Configuration& c);

}  // namespace libopt::vls
