#pragma once
// The stage_mass driver's settings: built-in defaults (Table 1 and the three
// Tewari designs), optionally overridden by a TOML config:
//
//   [tradeoff]                       # the vehicle of the trade-off table
//   exhaust_velocity_mps = [...]     # per stage, bottom first
//   initial_mass_kg = [...]          # m_0,k
//   final_mass_kg = [...]            # m_f,k
//   payload_kg = 1134.2061
//
//   [design]                         # one design replaces the three defaults
//   name = "my_vehicle"              # letters, digits, '_' and '-', at most 64
//   delta_v_mps = 9500.0
//   payload_kg = 5000.0
//   specific_impulse_s = [200, 300]  # or exhaust_velocity_mps = [...]
//   structural_ratio = [0.07, 0.05]  # each strictly between 0 and 1
//
//   [solver]
//   methods = ["sweep", "nlopt", "lagrange"]  # cross-checked (the sweep: at most 5 stages)
//   nlopt_algorithm = "slsqp"        # or "auglag_lbfgs", "auglag_mma" (less accurate)
//   sweep_points = 201               # grid points per alpha
//   agreement_tolerance = 1e-8       # max lambda difference between methods
//
// Keys left out keep their defaults ([design] defaults: Tewari 8.5, β2 = 1.5).

#include "cases.h"
#include "driver/config.h"

namespace stage_mass_driver {

struct Settings {
  TradeoffCase tradeoff = table1_case();
  std::vector<DesignCase> designs = default_designs();
  CaseOptions options;
};

constexpr std::size_t kMaxDesignNameLength = 64;  // it names files: sweep_<name>.csv

// Throws driver::ConfigError naming the key on any problem with `config`.
// `cli_methods`, when not empty, replaces solver.methods (--methods).
Settings read_settings(driver::Config& config, const std::vector<std::string>& cli_methods = {});

}  // namespace stage_mass_driver
