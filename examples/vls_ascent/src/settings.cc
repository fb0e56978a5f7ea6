#include "settings.h"

#include <cmath>
#include <stdexcept>

namespace vls_ascent {

using namespace libopt;

namespace {

constexpr double kDeg = M_PI / 180.0;

// The 3-D target from the file and the command line (after the planar keys).
void read_3d(driver::Config& file, const Cli3d& cli, Settings& s) {
  const vls::Configuration& c = s.config;
  Mission3d& m = s.mission3d;
  const bool file_altitude = file.has("mission.target_altitude_km");
  const bool file_inclination = file.has("mission.inclination_deg");
  const bool file_pad = file.has("mission.pad_velocity");
  const bool file_branch = file.has("mission.azimuth_branch");
  if (s.model != "3d") {
    if (file_altitude || file_inclination || file_pad || file_branch)
      throw driver::ConfigError("config '" + file.source() +
                                "': mission.target_altitude_km, mission.inclination_deg, mission.pad_velocity "
                                "and mission.azimuth_branch belong to the 3-D model: set model = \"3d\" (or --model 3d)");
    if (!std::isnan(cli.inclination_deg) || !std::isnan(cli.altitude_km))
      throw driver::ConfigError("--inclination-deg and --altitude-km need --model 3d");
    return;
  }
  m.target_radius_m = c.mission.target_radius_m;
  if (file_altitude) {
    if (file.has("mission.target_radius_m"))
      throw driver::ConfigError("config '" + file.source() +
                                "': give mission.target_altitude_km or mission.target_radius_m, not both");
    double h = 0.0;
    file.read("mission.target_altitude_km", h, 1e-3, 1e6);
    m.target_radius_m = c.environment.earth_radius_m + 1000.0 * h;
  }
  if (!std::isnan(cli.altitude_km)) m.target_radius_m = c.environment.earth_radius_m + 1000.0 * cli.altitude_km;
  double inclination_deg = std::abs(c.environment.latitude_deg);
  file.read("mission.inclination_deg", inclination_deg, 0.0, 180.0);
  if (!std::isnan(cli.inclination_deg)) inclination_deg = cli.inclination_deg;
  m.inclination_rad = inclination_deg * kDeg;
  std::string pad = "earth_rotation", branch = "northward";
  file.read("mission.pad_velocity", pad, {"earth_rotation", "mission_tangential"});
  file.read("mission.azimuth_branch", branch, {"northward", "southward"});
  m.pad_velocity = pad == "earth_rotation" ? vls::PadVelocity::kEarthRotation : vls::PadVelocity::kMissionTangential;
  m.branch = branch == "northward" ? vls::AzimuthBranch::kNorthward : vls::AzimuthBranch::kSouthward;
  if (!(m.target_radius_m > c.mission.initial_radius_m))
    throw driver::ConfigError("3-D target radius " + std::to_string(m.target_radius_m) +
                              " m must exceed the pad radius " + std::to_string(c.mission.initial_radius_m) +
                              " m: raise --altitude-km / mission.target_altitude_km");
  try {
    vls::check_inclination(c, m.inclination_rad);
  } catch (const std::invalid_argument& e) {
    throw driver::ConfigError(std::string(e.what()) + " (--inclination-deg / mission.inclination_deg)");
  }
}

}  // namespace

Settings read_settings(driver::Config& file, const std::string& cli_config_name,
                       const std::string& cli_method, int cli_threads, const Cli3d& cli3d) {
  Settings s;
  file.read("model", s.model, {"planar", "3d"});
  if (!cli3d.model.empty()) s.model = cli3d.model;
  file.read("config_name", s.config_name, vls::configuration_names());
  if (!cli_config_name.empty()) s.config_name = cli_config_name;
  s.config = vls::named_configuration(s.config_name);
  vls::Configuration& c = s.config;

  file.read("solver.method", s.solve.method, {"collocation", "shooting", "direct", "direct+indirect"});
  file.read("solver.residual_tolerance", s.solve.residual_tolerance, 1e-12, 1e-3);
  file.read("solver.guess_nodes", s.solve.guess_nodes, 3, 1000);
  file.read("solver.segments", s.solve.shooting_segments, 1, 1000);
  file.read("solver.threads", s.solve.threads, 0, 256);
  if (!cli_method.empty()) s.solve.method = cli_method;
  if (cli_threads >= 0) s.solve.threads = cli_threads;

  vls::Mission& m = c.mission;
  file.read_positive("mission.initial_radius_m", m.initial_radius_m);
  file.read("mission.initial_tangential_mps", m.initial_tangential_mps, -2e4, 2e4);
  file.read_positive("mission.liftoff_mass_kg", m.liftoff_mass_kg);
  file.read_positive("mission.target_radius_m", m.target_radius_m);
  file.read("mission.reference_dry_mass_kg", m.reference_dry_mass_kg, 0.0, 1e9);
  file.read("mission.coast_before_last_stage", m.coast_before_last_stage);
  file.read("mission.max_dynamic_pressure_pa", s.solve.problem.max_dynamic_pressure_pa, 0.0, 1e8);
  file.read("mission.coast_guess_s", s.solve.problem.coast_guess_s, 1.0, 1e5);

  vls::Environment& e = c.environment;
  file.read_positive("environment.mu", e.mu);
  file.read_positive("environment.earth_radius_m", e.earth_radius_m);
  file.read("environment.omega_e", e.omega_e, -1e-2, 1e-2);
  file.read("environment.latitude_deg", e.latitude_deg, -90.0, 90.0);
  file.read("environment.reference_area_m2", e.reference_area_m2, 0.0, 1e3);
  std::string aero = "fits";
  file.read("environment.aero_model", aero, {"fits", "pchip"});
  e.aero_model = aero == "pchip" ? vls::AeroModel::kPchipTables : vls::AeroModel::kThesisFits;

  for (size_t i = 0; i < c.stages.size(); ++i) {
    const std::string t = "stage" + std::to_string(i + 1) + ".";
    vls::Stage& st = c.stages[i];
    file.read_positive(t + "propellant_kg", st.propellant_kg);
    file.read_positive(t + "mass_flow_kgps", st.mass_flow_kgps);
    file.read_positive(t + "thrust_n", st.thrust_n);
    file.read(t + "dropped_mass_kg", st.dropped_mass_kg, 0.0, 1e9);
    file.read(t + "aero_set", st.aero_set, 0, 2);
  }
  if (file.has("stage" + std::to_string(c.stages.size() + 1))) {
    throw driver::ConfigError("config '" + file.source() + "': configuration '" + s.config_name +
                              "' has " + std::to_string(c.stages.size()) +
                              " stages; keys stage1 .. stage" + std::to_string(c.stages.size()) +
                              " only");
  }
  try {
    vls::validate(c);
  } catch (const std::invalid_argument& err) {
    if (file.source().empty()) throw driver::ConfigError(err.what());
    throw driver::ConfigError("config '" + file.source() + "': " + err.what());
  }
  read_3d(file, cli3d, s);
  file.reject_unknown_keys();
  return s;
}

}  // namespace vls_ascent
