#include "cases.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>

namespace stage_mass_driver {

using libopt::Status;
using libopt::stage_mass::StagingSolution;

TradeoffCase table1_case() {
  TradeoffCase c;
  c.exhaust_velocity_mps = {2363.3, 2844.9, 2844.9, 4463.6};
  c.initial_mass_kg = {109426.68, 52847.73, 19806.11, 6046.91};
  c.final_mass_kg = {54426.68, 23869.02, 7010.05, 1478.10};
  c.payload_kg = 1134.2061;
  return c;
}

const std::vector<double>& table1_printed_dmL_dms() {
  static const std::vector<double> v = {-0.008295, -0.033136, -0.132791, -1.0};
  return v;
}

const std::vector<double>& table1_printed_dmL_dmp() {
  static const std::vector<double> v = {0.008209, 0.012165, 0.021458, 0.147768};
  return v;
}

TradeoffReport run_tradeoff(const TradeoffCase& c) {
  TradeoffReport r;
  r.vehicle = libopt::stage_mass::StageMasses::from_initial_final(
      c.exhaust_velocity_mps, c.initial_mass_kg, c.final_mass_kg, c.payload_kg);
  r.closed_form = libopt::stage_mass::tradeoff_closed_form(r.vehicle);
  r.autodiff = libopt::stage_mass::tradeoff_autodiff(r.vehicle);
  for (std::size_t k = 0; k < r.vehicle.stages(); ++k) {
    r.max_autodiff_difference =
        std::max({r.max_autodiff_difference, std::fabs(r.closed_form.dmL_dms[k] - r.autodiff.dmL_dms[k]),
                  std::fabs(r.closed_form.dmL_dmp[k] - r.autodiff.dmL_dmp[k])});
  }
  r.delta_v_mps = r.vehicle.delta_v_mps();
  return r;
}

std::vector<DesignCase> default_designs() { return libopt::stage_mass::tewari_designs(); }

const std::vector<std::string>& all_methods() {
  static const std::vector<std::string> methods = {"sweep", "nlopt", "lagrange"};
  return methods;
}

DesignReport run_design(const DesignCase& design, const CaseOptions& options) {
  DesignReport r;
  r.design = design;
  const auto check = libopt::stage_mass::check_staging_problem(design.problem);
  r.max_delta_v_mps = check.max_delta_v_mps;
  if (!check.ok()) {
    r.status = check.status;
    r.message = check.message;
    return r;
  }
  auto uses = [&options](const std::string& m) {
    return std::find(options.methods.begin(), options.methods.end(), m) != options.methods.end();
  };
  if (options.methods.empty()) throw std::invalid_argument("stage_mass: no method chosen");
  std::vector<std::pair<std::string, const StagingSolution*>> methods;
  if (uses("sweep")) {
    r.sweep = libopt::stage_mass::solve_sweep(design.problem, options.sweep);
    methods.emplace_back("sweep", &r.sweep.solution);
  }
  if (uses("nlopt")) {
    r.nlopt = solve_nlopt_staging(design.problem, options.nlopt);
    methods.emplace_back("nlopt", &r.nlopt.solution);
  }
  if (uses("lagrange")) {
    r.lagrange = libopt::stage_mass::solve_lagrange(design.problem);
    methods.emplace_back("lagrange", &r.lagrange.solution);
  }
  for (const auto& m : methods) r.methods.push_back(m.first);
  for (const auto& [name, s] : methods) {
    if (!s->usable()) {
      r.status = s->status;
      r.message = name + " " + libopt::to_string(s->status) + ": " + s->message;
      return r;
    }
  }
  r.active_bounds_agree = true;
  for (const auto& [name_a, a] : methods) {
    for (const auto& [name_b, b] : methods) {
      r.active_bounds_agree = r.active_bounds_agree && a->active_bounds == b->active_bounds;
      for (std::size_t k = 0; k < a->lambda.size(); ++k) {
        r.max_lambda_difference = std::max(r.max_lambda_difference, std::fabs(a->lambda[k] - b->lambda[k]));
      }
      r.max_lambda_T_difference = std::max(r.max_lambda_T_difference, std::fabs(a->lambda_T - b->lambda_T));
    }
  }
  // The closed form is the most accurate: report it, verified by the others
  // (the methods run in the order sweep, nlopt, lagrange).
  r.solution = *methods.back().second;
  r.masses = libopt::stage_mass::stage_masses(design.problem, r.solution.lambda);
  r.optimality = libopt::stage_mass::check_optimality(design.problem, r.solution.lambda);
  if (!r.active_bounds_agree) {
    r.status = Status::kUnverified;
    r.message = "the methods disagree on which stages sit at lambda = 1";
  } else if (r.max_lambda_difference > options.agreement_tolerance) {
    r.status = Status::kUnverified;
    r.message = "the methods disagree on lambda by " + std::to_string(r.max_lambda_difference) +
                " (tolerance " + std::to_string(options.agreement_tolerance) + ")";
  } else if (!r.optimality.satisfied) {
    r.status = Status::kUnverified;
    r.message = "optimality check failed: " + r.optimality.message;
  } else {
    r.status = Status::kConverged;
  }
  return r;
}

}  // namespace stage_mass_driver
