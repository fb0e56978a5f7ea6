#include "settings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stage_mass_driver {
namespace {

[[noreturn]] void fail(const driver::Config& config, const std::string& key, const std::string& what) {
  throw driver::ConfigError("config '" + config.source() + "': key '" + key + "' " + what);
}

void require_each(const driver::Config& config, const std::string& key, const std::vector<double>& v,
                  double min_exclusive, double max_exclusive, const std::string& range) {
  if (v.empty()) fail(config, key, "must not be empty: give one value per stage");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] > min_exclusive && v[i] < max_exclusive)) {
      std::ostringstream s;
      s << "element " << i << " is " << v[i] << "; each must lie in " << range;
      fail(config, key, s.str());
    }
  }
}

void require_size(const driver::Config& config, const std::string& key, const std::vector<double>& v,
                  std::size_t size, const std::string& other) {
  if (v.size() != size) {
    fail(config, key, "has " + std::to_string(v.size()) + " elements but " + other + " has " +
                          std::to_string(size) + ": give one per stage");
  }
}

void read_tradeoff(driver::Config& config, TradeoffCase& t) {
  config.read("tradeoff.exhaust_velocity_mps", t.exhaust_velocity_mps);
  config.read("tradeoff.initial_mass_kg", t.initial_mass_kg);
  config.read("tradeoff.final_mass_kg", t.final_mass_kg);
  config.read_positive("tradeoff.payload_kg", t.payload_kg);
  const double inf = HUGE_VAL;
  require_each(config, "tradeoff.exhaust_velocity_mps", t.exhaust_velocity_mps, 0, inf, "(0, inf) m/s");
  require_each(config, "tradeoff.initial_mass_kg", t.initial_mass_kg, 0, inf, "(0, inf) kg");
  require_each(config, "tradeoff.final_mass_kg", t.final_mass_kg, 0, inf, "(0, inf) kg");
  const std::size_t n = t.exhaust_velocity_mps.size();
  require_size(config, "tradeoff.initial_mass_kg", t.initial_mass_kg, n, "tradeoff.exhaust_velocity_mps");
  require_size(config, "tradeoff.final_mass_kg", t.final_mass_kg, n, "tradeoff.exhaust_velocity_mps");
  try {
    run_tradeoff(t);  // consistency of the masses (m_f,k ≥ m_0,k+1, ...)
  } catch (const std::invalid_argument& e) {
    fail(config, "tradeoff", std::string("describes an impossible vehicle: ") + e.what());
  }
}

bool has_design(driver::Config& config) {
  // Ask key by key: has("design") would mark every design.* key as known.
  bool any = false;
  for (const char* key : {"design.name", "design.delta_v_mps", "design.payload_kg",
                          "design.specific_impulse_s", "design.exhaust_velocity_mps",
                          "design.structural_ratio"}) {
    any = config.has(key) || any;
  }
  return any;
}

DesignCase read_design(driver::Config& config) {
  DesignCase d = default_designs().front();
  d.name = "custom";
  config.read("design.name", d.name);
  if (d.name.empty() || d.name.size() > kMaxDesignNameLength ||
      d.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos) {
    fail(config, "design.name",
         "must be 1 to " + std::to_string(kMaxDesignNameLength) +
             " characters long and use only letters, digits, '_' and '-' (it names the output files)");
  }
  config.read_positive("design.delta_v_mps", d.problem.delta_v_mps);
  config.read_positive("design.payload_kg", d.problem.payload_kg);
  const double inf = HUGE_VAL;
  if (config.has("design.specific_impulse_s") && config.has("design.exhaust_velocity_mps")) {
    fail(config, "design.specific_impulse_s", "and 'design.exhaust_velocity_mps' both given: give one");
  }
  if (config.has("design.specific_impulse_s")) {
    std::vector<double> isp;
    config.read("design.specific_impulse_s", isp);
    require_each(config, "design.specific_impulse_s", isp, 0, inf, "(0, inf) s");
    d.problem.exhaust_velocity_mps.clear();
    for (double s : isp) d.problem.exhaust_velocity_mps.push_back(s * libopt::stage_mass::kStandardGravity);
  }
  config.read("design.exhaust_velocity_mps", d.problem.exhaust_velocity_mps);
  require_each(config, "design.exhaust_velocity_mps", d.problem.exhaust_velocity_mps, 0, inf, "(0, inf) m/s");
  config.read("design.structural_ratio", d.problem.structural_ratio);
  require_each(config, "design.structural_ratio", d.problem.structural_ratio, 0, 1, "(0, 1)");
  require_size(config, "design.structural_ratio", d.problem.structural_ratio,
               d.problem.exhaust_velocity_mps.size(),
               config.has("design.specific_impulse_s") ? "design.specific_impulse_s"
                                                        : "design.exhaust_velocity_mps");
  return d;
}

}  // namespace

Settings read_settings(driver::Config& config, const std::vector<std::string>& cli_methods) {
  Settings s;
  read_tradeoff(config, s.tradeoff);
  if (has_design(config)) s.designs = {read_design(config)};
  config.read("solver.methods", s.options.methods, all_methods());
  if (!cli_methods.empty()) s.options.methods = cli_methods;
  std::string algorithm = libopt::to_string(s.options.nlopt.algorithm);
  config.read("solver.nlopt_algorithm", algorithm, {"slsqp", "auglag_lbfgs", "auglag_mma"});
  libopt::parse_nlopt_algorithm(algorithm, &s.options.nlopt.algorithm);
  config.read("solver.sweep_points", s.options.sweep.points_per_dimension, 3, 2001);
  config.read("solver.agreement_tolerance", s.options.agreement_tolerance, 1e-15, 1e-2);
  config.reject_unknown_keys();
  // Before any work: the sweep's cost grows like 50^(N-1).
  const bool sweep = std::find(s.options.methods.begin(), s.options.methods.end(), "sweep") !=
                     s.options.methods.end();
  for (const DesignCase& d : s.designs) {
    if (sweep && static_cast<int>(d.problem.stages()) > s.options.sweep.max_stages) {
      throw driver::ConfigError(
          "design '" + d.name + "' has " + std::to_string(d.problem.stages()) + " stages; the sweep handles at most " +
          std::to_string(s.options.sweep.max_stages) +
          " (its cost grows exponentially): leave it out with --methods lagrange,nlopt or, in the config, "
          "[solver] methods = [\"nlopt\", \"lagrange\"]");
    }
  }
  return s;
}

}  // namespace stage_mass_driver
