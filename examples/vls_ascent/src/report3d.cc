#include "report3d.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vls_ascent {

using namespace libopt;

namespace {

constexpr double kDeg = 180.0 / M_PI;

nlohmann::json miss_json(const OrbitMiss& m) {
  return {{"r_m", m.radius_m},
          {"radial_velocity_mps", m.radial_velocity_mps},
          {"speed_mps", m.speed_mps},
          {"inclination_deg", m.inclination_deg},
          {"scaled_max", m.scaled_max}};
}

// Angles continuous along a phase (no jumps of 2π), in degrees.
double unwrapped(double previous, double angle, bool first) {
  return first ? std::remainder(angle, 2 * M_PI) : previous + std::remainder(angle - previous, 2 * M_PI);
}

}  // namespace

double final_mass_3d(const Ascent3dResult& r) {
  const auto& last = r.trajectory.phases.back();
  return last.x(6, last.x.cols() - 1);
}

double final_time_3d(const Ascent3dResult& r) {
  return r.trajectory.event_times(r.trajectory.event_times.size() - 1);
}

std::vector<double> staging_times_3d(const Ascent3dResult& r, double* coast_s) {
  const vls::PhaseLayout layout = vls::phase_layout(r.config);
  std::vector<double> staging;
  double coast = 0.0;
  for (int k = 0; k < layout.num_phases(); ++k) {
    if (layout.stage_of_phase[k] < 0)
      coast = r.trajectory.event_times(k + 1) - r.trajectory.event_times(k);
    else if (k + 1 < layout.num_phases())
      staging.push_back(r.trajectory.event_times(k + 1));
  }
  if (coast_s) *coast_s = coast;
  return staging;
}

nlohmann::json summary_json_3d(const std::string& config_name, const std::string& method,
                               const Ascent3dResult& r) {
  using nlohmann::json;
  const vls::DeltaVBudget budget = vls::delta_v_budget(r.config);
  const Mission3d& m = r.mission;
  json s = {{"status", to_string(r.status)},
            {"message", r.message},
            {"config", config_name},
            {"model", "3d"},
            {"method", method},
            {"strategy", r.strategy},
            {"iterations", r.iterations},
            {"solves", r.solves},
            {"evaluations",
             {{"rhs", r.evaluations.rhs}, {"jacobian", r.evaluations.jacobian}, {"hessian", r.evaluations.hessian}}},
            {"wall_time_s", r.wall_time_s},
            {"target",
             {{"inclination_deg", m.inclination_rad * kDeg},
              {"radius_m", m.target_radius_m},
              {"altitude_km", (m.target_radius_m - r.config.environment.earth_radius_m) / 1000.0},
              {"pad_velocity", m.pad_velocity == vls::PadVelocity::kEarthRotation ? "earth_rotation"
                                                                                   : "mission_tangential"},
              {"azimuth_branch", m.branch == vls::AzimuthBranch::kNorthward ? "northward" : "southward"}}},
            {"delta_v_budget",
             {{"ideal_mps", budget.ideal_mps},
              {"per_stage_mps", budget.per_stage_mps},
              {"required_before_losses_mps", budget.required_mps}}}};
  if (r.status == Status::kUnreachable) {
    const Closest3d& c = r.closest;
    json closest = {{"method", "minimum-violation solve: orbit-insertion conditions as a scaled "
                               "least-squares penalty, direct transcription (Ipopt)"},
                    {"status", to_string(c.status)},
                    {"t_s", c.time_s},
                    {"r_m", c.radius_m},
                    {"speed_mps", c.speed_mps},
                    {"inclination_deg", c.inclination_deg},
                    {"m_kg", c.mass_kg},
                    {"miss", miss_json(c.miss)}};
    s["unreachable"] = {{"evidence", r.evidence}, {"closest_reachable_state", closest}};
    return s;
  }
  if (r.trajectory.phases.empty()) return s;
  const Verification3d& v = r.verification;
  double coast = 0.0;
  const std::vector<double> staging = staging_times_3d(r, &coast);
  const double mf = final_mass_3d(r);
  s["final_time_s"] = final_time_3d(r);
  s["final_mass_kg"] = mf;
  s["payload_kg"] = mf - r.config.mission.reference_dry_mass_kg;
  s["staging_times_s"] = staging;
  s["coast_s"] = coast;
  s["launch_azimuth_deg"] = r.launch_azimuth_deg;
  s["inclination_deg"] = v.inclination_deg;
  s["solution_method"] = r.method;
  s["boundary_residual_max"] = v.boundary_residual_max;
  s["hamiltonian_max_abs"] = v.hamiltonian_max_abs;
  s["hamiltonian_min_curvature"] = v.min_hamiltonian_curvature;
  s["resimulation_error"] = miss_json(v.resimulation);
  s["max_dynamic_pressure_pa"] = v.max_dynamic_pressure_pa;
  s["last_stage_propellant_used_kg"] = v.last_stage_propellant_used_kg;
  s["last_stage_propellant_kg"] = v.last_stage_propellant_kg;
  json checks = json::array();
  for (const VerificationCheck& c : v.checks)
    checks.push_back({{"name", c.name}, {"value", c.value}, {"threshold", c.threshold}, {"passed", c.passed},
                      {"detail", c.detail}});
  s["checks"] = checks;
  s["verified"] = v.passed;
  return s;
}

driver::CsvTable trajectory_csv_3d(const Ascent3dResult& r) {
  driver::CsvTable csv({"t_s",        "phase",       "rx_m",        "ry_m",        "rz_m",
                        "vx_mps",     "vy_mps",      "vz_mps",      "m_kg",        "altitude_m",
                        "speed_mps",  "pitch_deg",   "heading_deg", "lambda_rx",   "lambda_ry",
                        "lambda_rz",  "lambda_vx",   "lambda_vy",   "lambda_vz",   "lambda_m",
                        "H"});
  const double Re = r.config.environment.earth_radius_m;
  for (size_t k = 0; k < r.trajectory.phases.size(); ++k) {
    const PhaseTrajectory& p = r.trajectory.phases[k];
    double pitch = 0.0, heading = 0.0;
    for (Eigen::Index j = 0; j < p.t.size(); ++j) {
      if (p.u.rows() == 2) {
        pitch = unwrapped(pitch, p.u(0, j), j == 0);
        heading = unwrapped(heading, p.u(1, j), j == 0);
      } else {
        pitch = heading = NAN;  // coast: no thrust direction
      }
      std::vector<double> row = {p.t(j), double(k)};
      for (int i = 0; i < 7; ++i) row.push_back(p.x(i, j));
      row.push_back(p.x.col(j).head<3>().norm() - Re);
      row.push_back(p.x.col(j).segment<3>(3).norm());
      row.push_back(pitch * kDeg);
      row.push_back(heading * kDeg);
      for (int i = 0; i < 7; ++i) row.push_back(p.lambda.rows() == 7 ? p.lambda(i, j) : NAN);
      row.push_back(p.H.size() == p.t.size() ? p.H(j) : NAN);
      csv.add_row(row);
    }
  }
  return csv;
}

std::vector<driver::PlotFigure> figures_3d(const std::string& title) {
  const std::string csv = "trajectory.csv";
  return {
      {"states_3d.png", title + ": 3-D ascent (ECI states)", 2,
       {{csv, "t_s", {"altitude_m"}, "altitude", "t (s)", "m"},
        {csv, "t_s", {"speed_mps"}, "inertial speed", "t (s)", "m/s"},
        {csv, "t_s", {"rx_m", "ry_m", "rz_m"}, "position", "t (s)", "m"},
        {csv, "t_s", {"vx_mps", "vy_mps", "vz_mps"}, "velocity", "t (s)", "m/s"},
        {csv, "t_s", {"m_kg"}, "mass", "t (s)", "kg"},
        {csv, "t_s", {"lambda_vx", "lambda_vy", "lambda_vz"}, "velocity costates", "t (s)", ""}}},
      {"control_3d.png", title + ": thrust direction and Hamiltonian", 1,
       {{csv, "t_s", {"pitch_deg"}, "pitch (above the local horizontal)", "t (s)", "deg"},
        {csv, "t_s", {"heading_deg"}, "heading (from north towards east)", "t (s)", "deg"},
        {csv, "t_s", {"H"}, "Hamiltonian (scaled)", "t (s)", ""}}},
  };
}

std::string final_report_3d(const Ascent3dResult& r) {
  std::ostringstream s;
  char line[320];
  s << "status: " << to_string(r.status) << " (" << r.message << ")\n";
  if (r.trajectory.phases.empty()) return s.str();
  const Verification3d& v = r.verification;
  std::snprintf(line, sizeof line,
                "final time %.3f s, final mass %.3f kg, payload %.3f kg, launch azimuth %.3f deg, "
                "inclination %.4f deg\n",
                final_time_3d(r), final_mass_3d(r), final_mass_3d(r) - r.config.mission.reference_dry_mass_kg,
                r.launch_azimuth_deg, v.inclination_deg);
  s << line;
  std::snprintf(line, sizeof line,
                "checks: boundary %.1e, max|H| %.1e, min H_uu %.2e, re-simulation (%.2f m, %.4f m/s radial, "
                "%.4f m/s, %.1e deg), max q %.0f Pa\n",
                v.boundary_residual_max, v.hamiltonian_max_abs, v.min_hamiltonian_curvature,
                v.resimulation.radius_m, v.resimulation.radial_velocity_mps, v.resimulation.speed_mps,
                v.resimulation.inclination_deg, v.max_dynamic_pressure_pa);
  s << line;
  std::snprintf(line, sizeof line, "last stage burned %.1f of %.1f kg; solve %.3f s (%s)\n",
                v.last_stage_propellant_used_kg, v.last_stage_propellant_kg, r.wall_time_s, r.strategy.c_str());
  s << line;
  return s.str();
}

}  // namespace vls_ascent
