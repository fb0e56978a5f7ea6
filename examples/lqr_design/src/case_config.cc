#include "case_config.h"

#include <filesystem>
#include <vector>

namespace lqr_design {
namespace {

// Reads a list of numbers into an Eigen vector of fixed length, each ≥ min.
void read_vector(driver::Config& config, const std::string& key, Eigen::VectorXd& value,
                 double min, bool strictly_positive) {
  if (!config.has(key)) return;
  std::vector<double> v(value.data(), value.data() + value.size());
  config.read(key, v, static_cast<std::size_t>(value.size()));
  for (double x : v) {
    if (x < min || (strictly_positive && !(x > 0))) {
      throw driver::ConfigError("config '" + config.source() + "': key '" + key +
                                "' entries must be " + (strictly_positive ? "> 0" : ">= 0"));
    }
  }
  value = Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void read_tolerances(driver::Config& config, const std::string& section, libopt::OdeOptions& ode) {
  config.read(section + ".rtol", ode.rtol, 1e-14, 1e-3);
  config.read(section + ".atol", ode.atol, 1e-16, 1e-2);
}

void read_rendezvous(driver::Config& c, RendezvousSettings& s) {
  const std::string p = "rendezvous.";
  c.read_positive(p + "mu_m3ps2", s.orbit.mu_m3ps2);
  c.read(p + "altitude_m", s.orbit.altitude_m, 0, 1e9);
  c.read_positive(p + "earth_radius_m", s.orbit.earth_radius_m);
  c.read_positive(p + "chaser_mass_kg", s.orbit.chaser_mass_kg);
  read_vector(c, p + "hbar_q", s.weights.hbar_q, 0, false);
  read_vector(c, p + "hbar_r", s.weights.hbar_r, 0, true);
  read_vector(c, p + "rvbar_q", s.weights.rvbar_q, 0, false);
  read_vector(c, p + "rvbar_r", s.weights.rvbar_r, 0, true);
  c.read_positive(p + "r_factor", s.weights.r_factor);
  c.read_positive(p + "q_factor", s.weights.q_factor);
  c.read(p + "n_max", s.n_max, 0, 50);
  read_vector(c, p + "x0_hbar", s.initial.hbar, -1e300, false);
  read_vector(c, p + "x0_vbar", s.initial.vbar, -1e300, false);
  read_vector(c, p + "x0_rbar", s.initial.rbar, -1e300, false);
  c.read(p + "settle_decay", s.settle_decay, 10, 1e15);
  // Every variant keeps its whole response: the upper end keeps the default
  // 33 variants near 300 MB (validate() bounds variants x samples too).
  c.read(p + "samples", s.samples, 2, kMaxSamples);
  read_tolerances(c, "rendezvous", s.ode);
}

void read_vlm(driver::Config& c, VlmSettings& s) {
  const std::string p = "vlm.";
  c.read(p + "table", s.table_path);
  if (!s.table_path.empty()) {
    // Only a regular file: a directory or a device (/dev/zero) is no table.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.table_path, ec)) {
      throw driver::ConfigError("config '" + c.source() + "': key 'vlm.table' names '" + s.table_path +
                                "', which is not a readable file");
    }
  }
  c.read(p + "design_time_s", s.design_time_s, 0, 1e4);
  Eigen::VectorXd q = s.weights.q_diag;
  read_vector(c, p + "q_diag", q, 0, false);
  s.weights.q_diag = q;
  c.read_positive(p + "r", s.weights.r);
  c.read_positive(p + "actuator_bandwidth_radps", s.actuator.bandwidth_radps);
  c.read(p + "deflection_limit_deg", s.actuator.limit_deg, 1e-6, 90);
  c.read(p + "ramp_start_s", s.scenario.ramp_start_s);
  c.read(p + "ramp_end_s", s.scenario.ramp_end_s);
  c.read(p + "ramp_deg", s.scenario.ramp_deg, -90, 90);
  c.read(p + "gust_peak_mps", s.scenario.gust_peak_mps, -1e3, 1e3);
  c.read(p + "gust_length_s", s.scenario.gust_length_s, 0, 1e3);
  c.read(p + "gust_centre_s", s.scenario.gust_centre_s);
  c.read(p + "pitch_start_deg", s.scenario.pitch_start_deg, -180, 180);
  c.read(p + "pitch_end_deg", s.scenario.pitch_end_deg, -180, 180);
  c.read(p + "pitch_start_s", s.scenario.pitch_start_s, 0, 1e4);
  c.read(p + "pitch_end_s", s.scenario.pitch_end_s, 0, 1e4);
  c.read(p + "step_horizon_s", s.step_horizon_s, 1e-2, kMaxStepHorizonS);
  c.read(p + "sim_start_s", s.sim_start_s, 0, 1e4);
  c.read(p + "report_end_s", s.report_end_s, 0, 1e4);
  c.read(p + "sim_end_s", s.sim_end_s, 0, 1e4);
  // Every output point is a row of vlm_flight.csv: 1 ms gives 82 000 rows.
  c.read(p + "output_step_s", s.output_step_s, kMinOutputStepS, 10);
  read_tolerances(c, "vlm", s.ode);
}

}  // namespace

DesignSettings read_settings(driver::Config& config) {
  DesignSettings settings;
  read_rendezvous(config, settings.rendezvous);
  read_vlm(config, settings.vlm);
  config.reject_unknown_keys();
  return settings;
}

}  // namespace lqr_design
