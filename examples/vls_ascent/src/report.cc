#include "report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vls_ascent {

using namespace libopt;

namespace {

constexpr double kDeg = 180.0 / M_PI;

double final_mass(const AscentResult& r) {
  const auto& last = r.trajectory.phases.back();
  return last.x(4, last.x.cols() - 1);
}

}  // namespace

nlohmann::json summary_json(const std::string& config_name, const std::string& method,
                            const AscentResult& r) {
  using nlohmann::json;
  const Reachability& reach = r.reachability;
  json s = {{"status", to_string(r.status)},
            {"message", r.message},
            {"config", config_name},
            {"method", method},
            {"strategy", r.strategy},
            {"iterations", r.iterations},
            {"continuation_steps", r.continuation_steps},
            {"evaluations",
             {{"rhs", r.evaluations.rhs}, {"jacobian", r.evaluations.jacobian}, {"hessian", r.evaluations.hessian}}},
            {"wall_time_s", r.wall_time_s},
            {"delta_v_budget",
             {{"ideal_mps", reach.budget.ideal_mps},
              {"per_stage_mps", reach.budget.per_stage_mps},
              {"required_before_losses_mps", reach.budget.required_mps}}}};
  if (r.status == Status::kUnreachable) {
    json closest = {{"method", "minimum-violation solve: final conditions as a scaled least-squares "
                               "penalty, direct transcription (Ipopt)"},
                    {"status", to_string(reach.closest_status)}};
    if (reach.closest_converged) {
      closest.update({{"t_s", reach.closest_time_s}, {"r_m", reach.closest_r_m},
                      {"u_mps", reach.closest_u_mps}, {"v_mps", reach.closest_v_mps},
                      {"m_kg", reach.closest_mass_kg}, {"miss_r_m", reach.miss_r_m},
                      {"miss_u_mps", reach.miss_u_mps}, {"miss_v_mps", reach.miss_v_mps}});
    } else {
      closest["message"] = reach.closest_message;
    }
    s["unreachable"] = {{"evidence", reach.evidence},
                        {"last_stage_propellant_needed_kg", reach.propellant_needed_kg},
                        {"last_stage_propellant_available_kg", reach.propellant_available_kg},
                        {"closest_reachable_state", closest}};
    return s;
  }
  if (r.cap.checked) {
    const CapFeasibility& f = r.cap;
    json cap = {{"evidence", f.evidence},
                {"cap_pa", f.cap_pa},
                {"method", "minimum-violation solve: q/q_ref - 1 <= s at every point, s minimised "
                           "(libopt::relax_path_constraints), direct transcription (Ipopt)"},
                {"status", to_string(f.status)}};
    if (f.status == Status::kConverged) {
      cap.update({{"min_peak_dynamic_pressure_pa", f.min_peak_pa},
                  {"min_peak_dynamic_pressure_resimulated_pa", f.min_peak_dense_pa},
                  {"t_s", f.final_time_s},
                  {"m_kg", f.final_mass_kg}});
    } else {
      cap["message"] = f.message;
    }
    s[f.infeasible ? "infeasible" : "cap_check"] = cap;
  }
  if (r.trajectory.phases.empty()) return s;
  const Verification& v = r.verification;
  const vls::PhaseLayout layout = vls::phase_layout(r.config);
  std::vector<double> staging;
  double coast = 0.0;
  for (int k = 0; k < layout.num_phases(); ++k) {
    if (layout.stage_of_phase[k] < 0) {
      coast = r.trajectory.event_times(k + 1) - r.trajectory.event_times(k);
    } else if (k + 1 < layout.num_phases() && layout.stage_of_phase[k] >= 0) {
      staging.push_back(r.trajectory.event_times(k + 1));
    }
  }
  const double mf = final_mass(r);
  s["final_time_s"] = r.trajectory.event_times(r.trajectory.event_times.size() - 1);
  s["final_mass_kg"] = mf;
  s["payload_kg"] = mf - r.config.mission.reference_dry_mass_kg;
  s["staging_times_s"] = staging;
  s["coast_s"] = coast;
  s["verified"] = r.status == Status::kConverged;
  json checks = json::array();
  for (const VerificationCheck& c : v.checks)
    checks.push_back({{"name", c.name},
                      {"value", std::isfinite(c.value) ? json(c.value) : json(nullptr)},
                      {"threshold", c.threshold},
                      {"passed", c.passed},
                      {"detail", c.detail}});
  s["verification_checks"] = checks;
  s["boundary_residual_max"] = v.boundary_residual_max;
  s["hamiltonian_max_abs"] = v.hamiltonian_max_abs;
  s["hamiltonian_min_curvature"] = v.min_hamiltonian_curvature;
  s["resimulation_error"] = {{"r_m", v.resimulation_error_r_m},
                             {"u_mps", v.resimulation_error_u_mps},
                             {"v_mps", v.resimulation_error_v_mps}};
  s["max_dynamic_pressure_pa"] = v.max_dynamic_pressure_pa;
  s["last_stage_propellant_used_kg"] = v.last_stage_propellant_used_kg;
  s["last_stage_propellant_kg"] = v.last_stage_propellant_kg;
  s["verified"] = v.passed;
  return s;
}

driver::CsvTable trajectory_csv(const AscentResult& r) {
  driver::CsvTable csv({"t_s", "phase", "r_m", "sigma_deg", "u_mps", "v_mps", "m_kg", "beta_deg",
                        "lambda_r", "lambda_sigma", "lambda_u", "lambda_v", "lambda_m", "H"});
  for (size_t k = 0; k < r.trajectory.phases.size(); ++k) {
    const PhaseTrajectory& p = r.trajectory.phases[k];
    double beta = 0.0;
    for (Eigen::Index j = 0; j < p.t.size(); ++j) {
      if (p.u.rows() > 0) {
        beta = j == 0 ? std::remainder(p.u(0, 0), 2 * M_PI)
                      : beta + std::remainder(p.u(0, j) - beta, 2 * M_PI);
      } else {
        beta = NAN;  // coast: no thrust direction
      }
      csv.add_row({p.t(j), double(k), p.x(0, j), p.x(1, j) * kDeg, p.x(2, j), p.x(3, j), p.x(4, j),
                   beta * kDeg, p.lambda(0, j), p.lambda(1, j), p.lambda(2, j), p.lambda(3, j),
                   p.lambda(4, j), p.H.size() == p.t.size() ? p.H(j) : NAN});
    }
  }
  return csv;
}

std::vector<driver::PlotFigure> figures(const std::string& title) {
  const std::string csv = "trajectory.csv";
  return {
      {"states_costates.png", title + ": states and costates (cf. thesis graphs 7.1-7.3)", 2,
       {{csv, "t_s", {"r_m"}, "r", "t (s)", "m"},
        {csv, "t_s", {"lambda_r"}, "lambda_r", "t (s)", ""},
        {csv, "t_s", {"sigma_deg"}, "sigma", "t (s)", "deg"},
        {csv, "t_s", {"lambda_sigma"}, "lambda_sigma", "t (s)", ""},
        {csv, "t_s", {"u_mps", "v_mps"}, "u, v", "t (s)", "m/s"},
        {csv, "t_s", {"lambda_u", "lambda_v"}, "lambda_u, lambda_v", "t (s)", ""},
        {csv, "t_s", {"m_kg"}, "m", "t (s)", "kg"},
        {csv, "t_s", {"lambda_m"}, "lambda_m", "t (s)", ""}}},
      {"control_hamiltonian.png", title + ": control and Hamiltonian (cf. thesis graph 7.4)", 1,
       {{csv, "t_s", {"beta_deg"}, "thrust elevation beta", "t (s)", "deg"},
        {csv, "t_s", {"H"}, "Hamiltonian (scaled)", "t (s)", ""}}},
  };
}

std::string final_report(const AscentResult& r) {
  std::ostringstream s;
  char line[256];
  s << "status: " << to_string(r.status) << " (" << r.message << ")\n";
  if (r.status == Status::kUnreachable) {
    const Reachability& reach = r.reachability;
    if (reach.closest_converged) {
      std::snprintf(line, sizeof line,
                    "closest reachable state (minimum-violation solve) at t = %.1f s: r %.0f m (miss %.0f m), "
                    "u %.1f m/s, v %.1f m/s (miss %.1f m/s), m %.1f kg\n",
                    reach.closest_time_s, reach.closest_r_m, reach.miss_r_m, reach.closest_u_mps,
                    reach.closest_v_mps, reach.miss_v_mps, reach.closest_mass_kg);
      s << line;
    } else {
      s << "closest reachable state: the minimum-violation solve ended " << to_string(reach.closest_status)
        << " (" << reach.closest_message << ")\n";
    }
    return s.str();
  }
  if (r.trajectory.phases.empty()) return s.str();
  const Verification& v = r.verification;
  std::snprintf(line, sizeof line, "final time %.3f s, final mass %.2f kg, payload %.2f kg\n",
                r.trajectory.event_times(r.trajectory.event_times.size() - 1), final_mass(r),
                final_mass(r) - r.config.mission.reference_dry_mass_kg);
  s << line;
  std::snprintf(line, sizeof line,
                "checks: boundary %.1e, max|H| %.1e, min H_bb %.2e, re-simulation (%.2f m, %.4f m/s, %.4f m/s), max q %.0f Pa\n",
                v.boundary_residual_max, v.hamiltonian_max_abs, v.min_hamiltonian_curvature,
                v.resimulation_error_r_m, v.resimulation_error_u_mps, v.resimulation_error_v_mps,
                v.max_dynamic_pressure_pa);
  s << line;
  std::snprintf(line, sizeof line, "last stage burned %.1f of %.1f kg; solve %.3f s (%s)\n",
                v.last_stage_propellant_used_kg, v.last_stage_propellant_kg, r.wall_time_s,
                r.strategy.c_str());
  s << line;
  return s.str();
}

}  // namespace vls_ascent
