#include "libopt/problems/stage_mass/staging_nlp.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "libopt/problems/stage_mass/rocket_equation.h"
#include "libopt/problems/stage_mass/scalar_root.h"

namespace libopt {
namespace stage_mass {
namespace {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

}  // namespace

StagingNlp::StagingNlp(StagingProblem problem, std::vector<int> fixed_at_one,
                       StagingObjective objective)
    : problem_(std::move(problem)), fixed_(std::move(fixed_at_one)), objective_(objective) {
  const ProblemCheck check = check_staging_problem(problem_);
  if (check.status == Status::kInvalidInput) throw std::invalid_argument(check.message);
  reduced_problem(problem_, fixed_);  // validates the indices
  free_ = stage_mass::free_stages(problem_.stages(), fixed_);
  if (free_.empty()) {
    throw std::invalid_argument("every stage is held at lambda = 1: leave at least one stage free");
  }
}

SmoothNlp StagingNlp::statement() const {
  SmoothNlp nlp;
  nlp.objective = [this](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return objective(x, g); };
  nlp.equalities.push_back(
      {"delta_v", [this](const Eigen::VectorXd& x, Eigen::VectorXd* g) { return delta_v_constraint(x, g); },
       1e-13});
  nlp.lower = lower_bounds();
  nlp.upper = upper_bounds();
  return nlp;
}

std::vector<double> StagingNlp::full_lambda(const Eigen::VectorXd& x) const {
  std::vector<double> reduced(x.data(), x.data() + x.size());
  return expand_lambda(reduced, fixed_, problem_.stages());
}

double StagingNlp::objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  const int n = dimension();
  std::vector<AD> lambda;
  for (int i = 0; i < n; ++i) lambda.emplace_back(x[i], n, i);
  const AD lambda_T = total_payload_ratio(lambda, lambda.size());
  AD value;
  if (objective_ == StagingObjective::kNegativeLogPayloadRatio) {
    using std::log;
    value = -log(lambda_T);
  } else {
    value = -lambda_T;
  }
  if (gradient) *gradient = value.derivatives();
  return value.value();
}

double StagingNlp::delta_v_constraint(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  const int n = dimension();
  // Fixed stages contribute ln(σ + (1 − σ)·1) = 0: only the free ones enter.
  std::vector<double> ve, sigma;
  for (int k : free_) {
    ve.push_back(problem_.exhaust_velocity_mps[k]);
    sigma.push_back(problem_.structural_ratio[k]);
  }
  std::vector<AD> lambda;
  for (int i = 0; i < n; ++i) lambda.emplace_back(x[i], n, i);
  const AD residual =
      (delta_v_from_ratios(ve, sigma, lambda) - problem_.delta_v_mps) / problem_.delta_v_mps;
  if (gradient) *gradient = residual.derivatives();
  return residual.value();
}

Eigen::VectorXd StagingNlp::lower_bounds() const {
  return Eigen::VectorXd::Constant(dimension(), kLowerBound);
}

Eigen::VectorXd StagingNlp::upper_bounds() const { return Eigen::VectorXd::Ones(dimension()); }

Eigen::VectorXd StagingNlp::initial_guess() const {
  const int n = dimension();
  auto residual = [&](double l) {
    return delta_v_constraint(Eigen::VectorXd::Constant(n, l), nullptr);
  };
  // Δv falls from its maximum (λ → 0) to 0 (λ = 1): a root in (0, 1) when
  // the Δv is reachable; otherwise start in the middle and let the solver say so.
  const RootResult root = brent_root(residual, 0.0, 1.0);
  const double l = root.converged && root.x > kLowerBound ? root.x : 0.5;
  return Eigen::VectorXd::Constant(n, l);
}

}  // namespace stage_mass
}  // namespace libopt
