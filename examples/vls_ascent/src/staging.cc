#include "staging.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "libopt/parameter_analysis.h"
#include "libopt/reachability.h"
#include "libopt/problems/vls/ascent.h"
#include "solve_options.h"

namespace vls_ascent {

using namespace libopt;
using vls::Configuration;

namespace {

double final_mass(const OcpTrajectory& tr) {
  const auto& last = tr.phases.back();
  return last.x(4, last.x.cols() - 1);
}

std::string fmt(const char* f, double a, double b = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, f, a, b);
  return buffer;
}

// Ideal Δv as flown: Σ c_i ln(m at ignition / m at burnout) over the burns.
double flown_delta_v(const Configuration& c, const OcpTrajectory& tr) {
  const vls::PhaseLayout layout = vls::phase_layout(c);
  double dv = 0.0;
  for (int k = 0; k < layout.num_phases(); ++k) {
    const int si = layout.stage_of_phase[k];
    if (si < 0) continue;
    const Eigen::MatrixXd& x = tr.phases[k].x;
    dv += c.stages[si].exhaust_velocity_mps() * std::log(x(4, 0) / x(4, x.cols() - 1));
  }
  return dv;
}

// The free-staging statement with every propellant mass fixed at `p`.
OcpProblem fixed_at(const OcpProblem& free, const std::vector<double>& p) {
  OcpProblem out = free;
  const std::vector<int> idx = free.free_parameters();
  for (size_t j = 0; j < idx.size(); ++j) out.fix_parameter(idx[j], p[j]);
  return out;
}

Guess without_costates(Guess g) {
  for (auto& ph : g.phases) ph.lambda.resize(0, 0);
  return g;
}

// A guess of the coast-on statement for the same vehicle without the coast
// (its phase and the ignition event dropped).
Guess drop_phase(const Guess& g, int phase) {
  Guess out = g;
  out.phases.erase(out.phases.begin() + phase);
  if (out.event_times.size()) {
    Eigen::VectorXd t(out.event_times.size() - 1);
    t << g.event_times.head(phase + 1), g.event_times.tail(g.event_times.size() - phase - 2);
    out.event_times = t;
  }
  if (!out.nu.empty()) out.nu.erase(out.nu.begin() + phase + 1);
  return out;
}

std::vector<double> free_values(const SolveResult& r) {
  return std::vector<double>(r.free_parameters.data(), r.free_parameters.data() + r.free_parameters.size());
}

// Flies the idealised design `flown` (its split fixed), from the nominal
// optimum's states and controls: the direct ascent; without a verified
// one, the closest reachable state decides between "unreachable" (the
// evidence) and a second ascent from the closest trajectory.
void fly_idealised(const OcpProblem& flown, const OcpTrajectory& nominal, const libopt::SolveOptions& direct,
                   double dry, StagingResult* out) {
  const Guess g = without_costates(to_guess(flown, nominal));
  // Capped like a sweep's warm solve: an unreachable design fails in
  // seconds instead of running Ipopt's restoration for minutes.
  libopt::SolveOptions capped = direct;
  capped.direct.max_iterations = 300;
  SolveResult r = libopt::solve(flown, capped, &g);
  if (!r.verified) {
    const libopt::Reachability c = closest_reachable(flown, flown.num_events() - 1, capped, &g);
    out->idealised_closest_solved = c.status == Status::kConverged;
    if (out->idealised_closest_solved) {
      const Eigen::MatrixXd& x = c.closest.trajectory.phases.back().x;
      out->idealised_miss_r_m = c.miss(0);
      out->idealised_miss_u_mps = c.miss(1);
      out->idealised_miss_v_mps = c.miss(2);
      out->idealised_closest_mass_kg = x(4, x.cols() - 1);
      out->idealised_closest_time_s = c.closest.trajectory.event_times.tail(1)(0);
    }
    if (out->idealised_closest_solved && !c.reachable) {
      out->idealised_flown_status = Status::kUnreachable;
      out->idealised_flown_message =
          fmt("orbit unreachable: the closest reachable state (minimum-violation solve, direct) misses it by "
              "%.0f m in radius, ", c.miss(0)) +
          fmt("%.1f m/s radially and %.1f m/s in horizontal speed", c.miss(1), c.miss(2)) +
          fmt(", with %.1f kg left at t = %.1f s", out->idealised_closest_mass_kg, out->idealised_closest_time_s) +
          " (the direct ascent: " + r.message + ")";
      return;
    }
    if (!out->idealised_closest_solved) {
      out->idealised_flown_status = r.status;
      out->idealised_flown_message = r.message + "; minimum-violation solve: " + c.message;
      return;
    }
    const Guess from_closest = without_costates(to_guess(flown, c.closest.trajectory));
    r = libopt::solve(flown, capped, &from_closest);
  }
  out->idealised_flown_verified = r.verified;
  out->idealised_flown_status = r.status;
  out->idealised_flown_message = r.message;
  if (r.verified) out->idealised_flown_margin_kg = final_mass(r.trajectory) - dry;
}

}  // namespace

StagingResult optimise_staging(const Configuration& config, const SolveOptions& options, const AscentResult& nominal,
                               int path_points) {
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  StagingResult out;
  const double dry = config.mission.reference_dry_mass_kg;
  if (nominal.trajectory.phases.empty() || nominal.status != Status::kConverged) {
    out.status = Status::kSolverFailure;
    out.message = "free staging needs the verified nominal optimum first: " + nominal.message;
    return out;
  }
  if (!config.mission.coast_before_last_stage)
    throw std::invalid_argument("--optimize-staging: the staging is optimised for the vehicle with its coast "
                                "(mission.coast_before_last_stage = true)");
  vls::AscentOptions ao = options.problem;
  ao.free_staging = true;
  const OcpProblem free = vls::make_problem(config, ao);
  const vls::PhaseLayout layout = vls::phase_layout(config);
  const int S = static_cast<int>(config.stages.size());
  std::vector<double> p_nominal;
  for (int j = 0; j + 1 < S; ++j) p_nominal.push_back(config.stages[j].propellant_kg);
  out.nominal_margin_kg = final_mass(nominal.trajectory) - dry;

  // 1. Direct, from the nominal optimum's states and controls.
  libopt::SolveOptions direct_options = solve_options(options);
  direct_options.method = SolveMethod::kDirect;
  const Guess from_nominal = without_costates(to_guess(free, nominal.trajectory));
  auto t = std::chrono::steady_clock::now();
  out.direct = libopt::solve(free, direct_options, &from_nominal);
  out.direct_wall_time_s = since(t);
  if (!out.direct.verified) {
    out.status = out.direct.status;
    out.message = "free staging, direct: " + out.direct.message;
    return out;
  }
  out.final_mass_direct_kg = final_mass(out.direct.trajectory);
  const OcpTrajectory& dt = out.direct.trajectory;
  out.coast_s = dt.event_times(layout.coast_phase + 1) - dt.event_times(layout.coast_phase);
  // A coast shorter than a millisecond is the NLP's zero (its duration at the bound t_{k+1} ≥ t_k).
  out.coast_collapsed = out.coast_s < 1e-3;

  // 2. Indirect, from the direct solution (costate estimates, ν, split).
  libopt::SolveOptions indirect_options = solve_options(options);
  indirect_options.method = SolveMethod::kCollocation;
  Configuration ci = config;
  OcpProblem indirect_problem = free;
  Guess from_direct = to_guess(free, out.direct);
  if (out.coast_collapsed) {
    ci.mission.coast_before_last_stage = false;
    indirect_problem = vls::make_problem(ci, ao);
    from_direct = drop_phase(from_direct, layout.coast_phase);
    out.indirect_statement = "without the coast phase (its length is zero at the optimum)";
  } else {
    out.indirect_statement = "as stated";
  }
  t = std::chrono::steady_clock::now();
  out.indirect = libopt::solve(indirect_problem, indirect_options, &from_direct);
  out.indirect_wall_time_s = since(t);
  {
    std::vector<HeldParameter> held;
    for (int i : out.indirect.held_parameters) {
      const ParameterSpec& s = indirect_problem.parameter(i);
      held.push_back({i, std::abs(s.lower - out.indirect.trajectory.parameters(i)) < 1e-9 * s.scale ? -1 : 1,
                      out.indirect.trajectory.parameters(i)});
      out.active_bounds.push_back(describe(indirect_problem, {held.back()}));
    }
  }
  const SolveResult& best = out.indirect.verified ? out.indirect : out.direct;
  if (out.indirect.verified) out.final_mass_indirect_kg = final_mass(out.indirect.trajectory);
  const std::vector<double> p_opt = free_values(best);
  const vls::StagingDesign design = vls::staging_design(config, p_opt);
  out.propellant_kg = design.propellant_kg;
  out.structure_kg = design.structure_kg;
  out.margin_kg = final_mass(best.trajectory) - dry;

  // 3. ∂margin/∂p = −∂J/∂p (J = −m(t_f)) from the costates.
  Eigen::VectorXd dJ;
  const std::vector<int> idx = free.free_parameters();
  if (parameter_gradient(fixed_at(free, p_nominal), nominal.trajectory, &dJ))
    for (int i : idx) out.dmargin_dp_nominal.push_back(-dJ(i));
  if (out.indirect.verified && parameter_gradient(indirect_problem, out.indirect.trajectory, &dJ))
    for (int i : idx) out.dmargin_dp_optimal.push_back(-dJ(i));

  // 4. The idealised design at the nominal trajectory's ideal Δv, then flown.
  out.nominal_delta_v_mps = flown_delta_v(config, nominal.trajectory);
  out.idealised = idealised_staging(config, out.nominal_delta_v_mps, ao.staging_bound_fraction);
  if (out.idealised.status == Status::kConverged) {
    t = std::chrono::steady_clock::now();
    // Flown above the ground: an unflyable design's closest reachable state
    // would otherwise lie below the surface.
    vls::AscentOptions above_ground = ao;
    above_ground.minimum_altitude_m = 0.0;
    fly_idealised(fixed_at(vls::make_problem(config, above_ground), out.idealised.propellant_kg), nominal.trajectory,
                  direct_options, dry, &out);
    out.idealised_flown_wall_time_s = since(t);
  }

  // 5. The margin along p(s) = p_nominal + s (p* − p_nominal), direct, warm.
  OcpTrajectory last = nominal.trajectory;
  for (int k = 0; k < path_points; ++k) {
    StagingPathPoint point;
    point.s = path_points > 1 ? double(k) / (path_points - 1) : 1.0;
    for (size_t j = 0; j < p_nominal.size(); ++j)
      point.propellant_kg.push_back(p_nominal[j] + point.s * (p_opt[j] - p_nominal[j]));
    const OcpProblem at = fixed_at(free, point.propellant_kg);
    const Guess g = without_costates(to_guess(at, last));
    const SolveResult r = libopt::solve(at, direct_options, &g);
    point.verified = r.verified;
    if (!r.trajectory.phases.empty()) {
      point.margin_kg = final_mass(r.trajectory) - dry;
      last = r.trajectory;
    }
    point.idealised_margin_kg = idealised_final_mass(config, point.propellant_kg, out.nominal_delta_v_mps) - dry;
    out.path.push_back(point);
  }

  out.wall_time_s = since(t0);
  const bool agree = out.indirect.verified &&
                     std::abs(out.final_mass_indirect_kg - out.final_mass_direct_kg) <= 1e-5 * out.final_mass_indirect_kg;
  out.status = out.indirect.verified ? Status::kConverged : Status::kUnverified;
  out.message = "staging optimised by the direct path only; the indirect solve: " + out.indirect.message;
  if (out.indirect.verified) {
    char b[64];
    std::snprintf(b, sizeof b, "%.1e", std::abs(out.final_mass_indirect_kg - out.final_mass_direct_kg) / out.final_mass_indirect_kg);
    out.message = fmt("staging optimised: margin %.2f kg (nominal %.2f kg); direct and indirect m(t_f) differ by ",
                      out.margin_kg, out.nominal_margin_kg) + b + " relative" + (agree ? "" : " (more than 1e-5)");
  }
  return out;
}

}  // namespace vls_ascent
