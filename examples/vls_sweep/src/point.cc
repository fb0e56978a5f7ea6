#include "point.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "libopt/solve_json.h"
#include "report3d.h"

namespace vls_sweep {

using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180.0;

// NaN as null (JSON has no NaN), and back.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double num(const json& j, const char* key) {
  const json& v = j.at(key);
  return v.is_null() ? NAN : v.get<double>();
}

std::string status_name(const vls_ascent::Ascent3dResult& r) {
  switch (r.status) {
    case libopt::Status::kConverged: return "converged";
    case libopt::Status::kUnverified: return "unverified";
    case libopt::Status::kUnreachable: return "unreachable";
    default: return "failed";
  }
}

}  // namespace

json SweepSettings::identity() const {
  const libopt::vls::Configuration& c = config;
  json stages = json::array();
  for (const auto& s : c.stages)
    stages.push_back({s.propellant_kg, s.mass_flow_kgps, s.thrust_n, s.dropped_mass_kg, s.aero_set});
  return {{"config_name", config_name},
          {"stages", stages},
          {"liftoff_mass_kg", c.mission.liftoff_mass_kg},
          {"latitude_deg", c.environment.latitude_deg},
          {"reference_dry_mass_kg", c.mission.reference_dry_mass_kg},
          {"method", solve.method},
          {"residual_tolerance", solve.residual_tolerance},
          {"guess_nodes", solve.guess_nodes},
          {"max_iterations", solve.direct_max_iterations},
          {"pad_velocity", pad_velocity == libopt::vls::PadVelocity::kEarthRotation ? "earth_rotation"
                                                                                     : "mission_tangential"},
          {"azimuth_branch", branch == libopt::vls::AzimuthBranch::kNorthward ? "northward" : "southward"},
          {"altitudes_km", grid.altitudes_km},
          {"inclinations_deg", grid.inclinations_deg}};
}

json PointRecord::to_json() const {
  return {{"index", index},
          {"altitude_km", altitude_km},
          {"inclination_deg", inclination_deg},
          {"status", status},
          {"verified", verified},
          {"start", start},
          {"warm_used", warm_used},
          {"method", method},
          {"final_mass_kg", num(final_mass_kg)},
          {"margin_kg", num(margin_kg)},
          {"final_time_s", num(final_time_s)},
          {"launch_azimuth_deg", num(launch_azimuth_deg)},
          {"inclination_achieved_deg", num(inclination_achieved_deg)},
          {"resim_radius_m", num(resim_radius_m)},
          {"resim_speed_mps", num(resim_speed_mps)},
          {"hamiltonian_max_abs", num(hamiltonian_max_abs)},
          {"closest_miss_radius_m", num(closest_miss_radius_m)},
          {"closest_miss_speed_mps", num(closest_miss_speed_mps)},
          {"closest_miss_inclination_deg", num(closest_miss_inclination_deg)},
          {"closest_mass_kg", num(closest_mass_kg)},
          {"iterations", iterations},
          {"solves", solves},
          {"message", message},
          {"rank", rank},
          {"wall_time_s", wall_time_s}};
}

PointRecord PointRecord::from_json(const json& j) {
  PointRecord r;
  try {
    r.index = j.at("index").get<int>();
    r.altitude_km = j.at("altitude_km").get<double>();
    r.inclination_deg = j.at("inclination_deg").get<double>();
    r.status = j.at("status").get<std::string>();
    r.verified = j.at("verified").get<bool>();
    r.start = j.at("start").get<std::string>();
    r.warm_used = j.at("warm_used").get<bool>();
    r.method = j.at("method").get<std::string>();
    r.final_mass_kg = num(j, "final_mass_kg");
    r.margin_kg = num(j, "margin_kg");
    r.final_time_s = num(j, "final_time_s");
    r.launch_azimuth_deg = num(j, "launch_azimuth_deg");
    r.inclination_achieved_deg = num(j, "inclination_achieved_deg");
    r.resim_radius_m = num(j, "resim_radius_m");
    r.resim_speed_mps = num(j, "resim_speed_mps");
    r.hamiltonian_max_abs = num(j, "hamiltonian_max_abs");
    r.closest_miss_radius_m = num(j, "closest_miss_radius_m");
    r.closest_miss_speed_mps = num(j, "closest_miss_speed_mps");
    r.closest_miss_inclination_deg = num(j, "closest_miss_inclination_deg");
    r.closest_mass_kg = num(j, "closest_mass_kg");
    r.iterations = j.at("iterations").get<int>();
    r.solves = j.at("solves").get<int>();
    r.message = j.at("message").get<std::string>();
    r.rank = j.at("rank").get<int>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("point record: ") + e.what());
  }
  return r;
}

PointOutcome solve_point(const SweepSettings& s, int p, const ParentSolution& parent, int rank) {
  const auto t0 = std::chrono::steady_clock::now();
  PointOutcome out;
  PointRecord& rec = out.record;
  rec.index = p;
  rec.altitude_km = s.grid.altitude_km(p);
  rec.inclination_deg = s.grid.inclination_deg(p);
  rec.rank = rank;
  const bool warm = !parent.guess_json.empty();
  rec.start = !warm ? "cold" : (parent.relaxed ? "warm-relaxed:" : "warm:") + std::to_string(parent.index);
  try {
    vls_ascent::Mission3d mission;
    mission.inclination_rad = rec.inclination_deg * kDeg;
    mission.target_radius_m = s.config.environment.earth_radius_m + 1000.0 * rec.altitude_km;
    mission.pad_velocity = s.pad_velocity;
    mission.branch = s.branch;
    vls_ascent::WarmStart3d start;
    if (warm) start = {libopt::guess_from_json(parent.guess_json), parent.relaxed};
    const vls_ascent::Ascent3dResult r =
        vls_ascent::solve_ascent_3d(s.config, mission, s.solve, warm ? &start : nullptr);
    rec.status = status_name(r);
    rec.verified = r.status == libopt::Status::kConverged;
    rec.warm_used = r.warm_started;
    rec.method = r.method;
    rec.iterations = r.iterations;
    rec.solves = r.solves;
    rec.message = r.message;
    if (!r.trajectory.phases.empty()) {
      rec.final_mass_kg = vls_ascent::final_mass_3d(r);
      rec.margin_kg = rec.final_mass_kg - s.config.mission.reference_dry_mass_kg;
      rec.final_time_s = vls_ascent::final_time_3d(r);
      rec.launch_azimuth_deg = r.launch_azimuth_deg;
      rec.inclination_achieved_deg = r.verification.inclination_deg;
      rec.resim_radius_m = r.verification.resimulation.radius_m;
      rec.resim_speed_mps = r.verification.resimulation.speed_mps;
      rec.hamiltonian_max_abs = r.verification.hamiltonian_max_abs;
    }
    if (r.unreachable) {
      rec.closest_miss_radius_m = r.closest.miss.radius_m;
      rec.closest_miss_speed_mps = r.closest.miss.speed_mps;
      rec.closest_miss_inclination_deg = r.closest.miss.inclination_deg;
      rec.closest_mass_kg = r.closest.mass_kg;
    }
    if (!r.solution.guess.phases.empty()) {
      out.guess_json = libopt::to_json(r.solution.guess);
      out.relaxed = r.solution.relaxed;
    }
  } catch (const std::exception& e) {
    // A point that throws (e.g. a warm start that does not fit) is a
    // failed point, recorded; the sweep goes on.
    rec.status = "failed";
    rec.message = std::string("exception: ") + e.what();
  }
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace vls_sweep
