#include "libopt/problems/stage_mass/staging_problem.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "format.h"
#include "libopt/problems/stage_mass/rocket_equation.h"

namespace libopt {
namespace stage_mass {
namespace {

void require_valid_stages(const StagingProblem& problem) {
  // Δv and payload are irrelevant here; check only what the formulas use.
  StagingProblem stages = problem;
  stages.delta_v_mps = 1e-300;  // always reachable
  stages.payload_kg = 1;
  const ProblemCheck check = check_staging_problem(stages);
  if (check.status == Status::kInvalidInput) throw std::invalid_argument(check.message);
}

void require_lambda(const StagingProblem& problem, const std::vector<double>& lambda) {
  if (lambda.size() != problem.stages()) {
    throw std::invalid_argument("lambda has " + std::to_string(lambda.size()) +
                                " entries for " + std::to_string(problem.stages()) +
                                " stages: give one payload ratio per stage");
  }
  for (std::size_t k = 0; k < lambda.size(); ++k) {
    if (!(lambda[k] > 0 && lambda[k] <= 1)) {
      throw std::invalid_argument("stage " + std::to_string(k) + ": payload ratio " +
                                  detail::num(lambda[k]) + " must lie in (0, 1]");
    }
  }
}

}  // namespace

double max_delta_v_mps(const StagingProblem& problem) {
  require_valid_stages(problem);
  double dv = 0;
  for (std::size_t k = 0; k < problem.stages(); ++k) {
    dv += stage_delta_v(problem.exhaust_velocity_mps[k], problem.structural_ratio[k]);
  }
  return dv;
}

double delta_v_mps(const StagingProblem& problem, const std::vector<double>& lambda) {
  if (lambda.size() != problem.stages()) require_lambda(problem, lambda);
  return delta_v_from_ratios(problem.exhaust_velocity_mps, problem.structural_ratio, lambda);
}

StageMassBreakdown stage_masses(const StagingProblem& problem, const std::vector<double>& lambda) {
  require_valid_stages(problem);
  require_lambda(problem, lambda);
  if (!(problem.payload_kg > 0) || !std::isfinite(problem.payload_kg)) {
    throw std::invalid_argument("payload mass must be positive and finite (got " +
                                detail::num(problem.payload_kg) + " kg)");
  }
  const std::size_t n = problem.stages();
  StageMassBreakdown m;
  m.payload_kg = problem.payload_kg;
  m.initial_mass_kg.assign(n, 0.0);
  m.propellant_kg.assign(n, 0.0);
  m.structure_kg.assign(n, 0.0);
  double above = problem.payload_kg;
  for (std::size_t k = n; k-- > 0;) {
    const double m0 = above / lambda[k];
    const double stage = lambda[k] == 1.0 ? 0.0 : m0 - above;
    m.initial_mass_kg[k] = m0;
    m.structure_kg[k] = problem.structural_ratio[k] * stage;
    m.propellant_kg[k] = (1.0 - problem.structural_ratio[k]) * stage;
    above = m0;
  }
  m.liftoff_mass_kg = above;
  return m;
}

std::vector<int> free_stages(std::size_t stages, const std::vector<int>& removed) {
  std::vector<int> free;
  for (int k = 0; k < static_cast<int>(stages); ++k) {
    if (std::find(removed.begin(), removed.end(), k) == removed.end()) free.push_back(k);
  }
  return free;
}

StagingProblem reduced_problem(const StagingProblem& problem, const std::vector<int>& removed) {
  for (int k : removed) {
    if (k < 0 || k >= static_cast<int>(problem.stages())) {
      throw std::invalid_argument("cannot remove stage " + std::to_string(k) + " of a " +
                                  std::to_string(problem.stages()) + "-stage problem");
    }
  }
  StagingProblem reduced = problem;
  reduced.exhaust_velocity_mps.clear();
  reduced.structural_ratio.clear();
  for (int k : free_stages(problem.stages(), removed)) {
    reduced.exhaust_velocity_mps.push_back(problem.exhaust_velocity_mps[k]);
    reduced.structural_ratio.push_back(problem.structural_ratio[k]);
  }
  return reduced;
}

std::vector<double> expand_lambda(const std::vector<double>& reduced_lambda,
                                  const std::vector<int>& removed, std::size_t stages) {
  const std::vector<int> free = free_stages(stages, removed);
  if (free.size() != reduced_lambda.size()) {
    throw std::invalid_argument("expand_lambda: " + std::to_string(reduced_lambda.size()) +
                                " payload ratios for " + std::to_string(free.size()) +
                                " free stages");
  }
  std::vector<double> lambda(stages, 1.0);
  for (std::size_t i = 0; i < free.size(); ++i) lambda[free[i]] = reduced_lambda[i];
  return lambda;
}

std::string StagingSolution::brief_report() const {
  std::ostringstream s;
  s << to_string(status) << ": lambda = (";
  for (std::size_t k = 0; k < lambda.size(); ++k) s << (k ? ", " : "") << detail::fixed(lambda[k], 8);
  s << "), lambda_T = " << detail::fixed(lambda_T, 8);
  if (!active_bounds.empty()) {
    s << ", at lambda = 1 (stage should not exist):";
    for (int k : active_bounds) s << " " << k;
  }
  if (!message.empty()) s << "; " << message;
  return s.str();
}

}  // namespace stage_mass
}  // namespace libopt
