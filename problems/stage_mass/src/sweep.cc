#include "libopt/problems/stage_mass/sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "libopt/problems/stage_mass/optimality.h"
#include "libopt/problems/stage_mass/rocket_equation.h"
#include "libopt/problems/stage_mass/scalar_root.h"

namespace libopt {
namespace stage_mass {
namespace {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

// ln α is kept within ±kLogAlphaLimit while bracketing: far beyond any
// physical stage ratio, short of overflow in λ_1·α.
constexpr double kLogAlphaLimit = 40.0;

// The sweep of one (possibly reduced) problem, in the lecture's variables:
// λ_1 of the bottom free stage and α_k = λ_k/λ_1 of the others.
class SweepModel {
 public:
  explicit SweepModel(const StagingProblem& p) : p_(p), n_(static_cast<int>(p.stages())) {}

  int dims() const { return n_ - 1; }
  int evaluations() const { return evaluations_; }

  // λ_k of every free stage for λ_1 and α (size dims()).
  template <typename T>
  std::vector<T> lambda(const T& lambda_1, const std::vector<T>& alpha) const {
    std::vector<T> l{lambda_1};
    for (const T& a : alpha) l.push_back(T(a * lambda_1));
    return l;
  }

  // Root λ_1 of eq. (8) for α; not capped at 1 (feasibility is judged apart).
  double lambda_1(const std::vector<double>& alpha) const {
    // Δv falls with λ_1, from Δv_max − Δv_req > 0 at λ_1 = 0 to −∞.
    auto residual = [&](double l) {
      ++evaluations_;
      return delta_v_from_ratios(p_.exhaust_velocity_mps, p_.structural_ratio, lambda(l, alpha)) -
             p_.delta_v_mps;
    };
    double upper = 1.0;
    while (residual(upper) > 0) upper *= 2;
    const RootResult root = brent_root(residual, 0.0, upper);
    if (!root.converged) throw std::logic_error("sweep: the Δv equation for lambda_1 did not converge");
    return root.x;
  }

  // ∂ ln λ_T / ∂ ln α_k (k = 2..N) along the Δv constraint, with dλ_1/dα_k
  // from AD of the rocket equation and the implicit-function theorem.
  std::vector<double> gradient(const std::vector<double>& alpha, double l1) const {
    const int size = n_;
    const AD l(l1, size, 0);
    std::vector<AD> a;
    for (int k = 0; k < dims(); ++k) a.emplace_back(alpha[k], size, 1 + k);
    const AD dv = delta_v_from_ratios(p_.exhaust_velocity_mps, p_.structural_ratio, lambda(l, a));
    const Eigen::VectorXd& h = dv.derivatives();
    std::vector<double> g;
    for (int k = 0; k < dims(); ++k) {
      const double dl_da = -h[1 + k] / h[0];
      g.push_back(1.0 + n_ * alpha[k] / l1 * dl_da);
    }
    return g;
  }

  SweepSample sample(const std::vector<double>& alpha) const {
    SweepSample s;
    s.alpha = alpha;
    s.lambda_1 = lambda_1(alpha);
    const std::vector<double> l = lambda(s.lambda_1, alpha);
    s.lambda_T = total_payload_ratio(l, l.size());
    s.feasible = std::all_of(l.begin(), l.end(), [](double x) { return x <= 1.0; });
    return s;
  }

  // Maximises ln λ_T over ln α[level..] with ln α[..level) fixed: nested
  // scalar roots of the (decreasing) partial derivatives. By the envelope
  // theorem the outer derivative needs no derivative of the inner optimum.
  bool maximise(int level, std::vector<double>& u, double step) const {
    if (level == dims()) return true;
    bool ok = true;
    auto derivative = [&](double x) {
      u[level] = x;
      ok = maximise(level + 1, u, step) && ok;
      const std::vector<double> alpha = exp_all(u);
      return gradient(alpha, lambda_1(alpha))[level];
    };
    const RootResult root = bracket_decreasing_root(derivative, u[level], step, -kLogAlphaLimit,
                                                    kLogAlphaLimit, 1e-13);
    if (!root.converged) return false;
    u[level] = root.x;
    return maximise(level + 1, u, step) && ok;
  }

  static std::vector<double> exp_all(const std::vector<double>& u) {
    std::vector<double> a;
    for (double x : u) a.push_back(std::exp(x));
    return a;
  }

 private:
  const StagingProblem& p_;
  int n_;
  mutable int evaluations_ = 0;
};

int grid_points(const SweepOptions& o, int dims) {
  if (dims == 0) return 1;
  int p = o.points_per_dimension;
  while (p > 2 && std::pow(static_cast<double>(p), dims) > o.max_grid_points) --p;
  return p;
}

// Grid sweep and refinement of one level; false if the refinement failed.
bool sweep_level(const StagingProblem& reduced, const SweepOptions& o, SweepLevel& level,
                 int* evaluations) {
  SweepModel model(reduced);
  const int dims = model.dims();
  const int p = grid_points(o, dims);
  level.points_per_dimension = p;
  const double u_min = std::log(o.alpha_min), u_max = std::log(o.alpha_max);
  const double du = dims == 0 ? 0.0 : (u_max - u_min) / (p - 1);
  long total = 1;
  for (int d = 0; d < dims; ++d) total *= p;
  std::vector<int> index(dims, 0);
  for (long i = 0; i < total; ++i) {
    long rest = i;
    for (int d = dims - 1; d >= 0; --d) {
      index[d] = static_cast<int>(rest % p);
      rest /= p;
    }
    std::vector<double> alpha;
    for (int d = 0; d < dims; ++d) alpha.push_back(std::exp(u_min + index[d] * du));
    level.samples.push_back(model.sample(alpha));
    const SweepSample& s = level.samples.back();
    const int at = static_cast<int>(i);
    if (level.best_sample < 0 || s.lambda_T > level.samples[level.best_sample].lambda_T) {
      level.best_sample = at;
    }
    if (s.feasible && (level.best_feasible_sample < 0 ||
                       s.lambda_T > level.samples[level.best_feasible_sample].lambda_T)) {
      level.best_feasible_sample = at;
    }
  }
  // Is the best feasible grid point against the infeasible region (λ_k > 1)?
  if (level.best_feasible_sample >= 0 && dims > 0) {
    long stride = 1;
    for (int d = dims - 1; d >= 0; --d) {
      const long i = level.best_feasible_sample;
      const int id = static_cast<int>((i / stride) % p);
      for (int side : {-1, 1}) {
        if (id + side < 0 || id + side >= p) continue;
        if (!level.samples[i + side * stride].feasible) level.best_feasible_on_edge = true;
      }
      stride *= p;
    }
  }
  // Refine from the best grid point, bounds ignored: the stationary point.
  std::vector<double> u;
  for (double a : level.samples[level.best_sample].alpha) u.push_back(std::log(a));
  const bool ok = model.maximise(0, u, dims == 0 ? 0.0 : du);
  const std::vector<double> alpha = SweepModel::exp_all(u);
  const double l1 = model.lambda_1(alpha);
  level.stationary_lambda = model.lambda(l1, alpha);
  level.stationary_lambda_T = total_payload_ratio(level.stationary_lambda, level.stationary_lambda.size());
  level.stationary_feasible = std::all_of(level.stationary_lambda.begin(), level.stationary_lambda.end(),
                                          [](double x) { return x <= 1.0; });
  *evaluations += model.evaluations();
  return ok;
}

}  // namespace

bool SweepOptions::validate(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (points_per_dimension < 3) return fail("points_per_dimension must be at least 3");
  if (max_grid_points < 1) return fail("max_grid_points must be positive");
  if (!(alpha_min > 0 && alpha_max > alpha_min && std::isfinite(alpha_max))) {
    return fail("alpha range must satisfy 0 < alpha_min < alpha_max < inf");
  }
  if (max_stages < 1) return fail("max_stages must be at least 1");
  return true;
}

SweepResult solve_sweep(const StagingProblem& problem, const SweepOptions& options) {
  SweepResult r;
  StagingSolution& s = r.solution;
  std::string why;
  if (!options.validate(&why)) {
    s.status = Status::kInvalidInput;
    s.message = "sweep options: " + why;
    return r;
  }
  const ProblemCheck check = check_staging_problem(problem);
  s.max_delta_v_mps = check.max_delta_v_mps;
  if (!check.ok()) {
    s.status = check.status;
    s.message = check.message;
    return r;
  }
  if (static_cast<int>(problem.stages()) > options.max_stages) {
    s.status = Status::kInvalidInput;
    s.message = "the sweep handles at most " + std::to_string(options.max_stages) +
                " stages (its cost grows exponentially); use the Lagrange or NLP method";
    return r;
  }
  std::vector<int> removed;
  for (;;) {
    SweepLevel level;
    level.stages = free_stages(problem.stages(), removed);
    const bool ok = sweep_level(reduced_problem(problem, removed), options, level, &s.evaluations);
    r.levels.push_back(level);
    if (!ok) {
      s.status = Status::kSolverFailure;
      s.message = "sweep refinement found no sign change of the payload-ratio derivative";
      return r;
    }
    if (level.stationary_feasible) break;
    // Stages whose stationary λ exceeds 1 should not exist (lecture step 8):
    // hold them at λ = 1 and sweep the remaining stages.
    for (std::size_t i = 0; i < level.stages.size(); ++i) {
      if (level.stationary_lambda[i] > 1.0) removed.push_back(level.stages[i]);
    }
    std::sort(removed.begin(), removed.end());
  }
  const SweepLevel& last = r.levels.back();
  s.active_bounds = removed;
  s.reduced_lambda = last.stationary_lambda;
  s.lambda = expand_lambda(last.stationary_lambda, removed, problem.stages());
  s.lambda_T = last.stationary_lambda_T;
  conclude_with_optimality_check(problem, &s);
  return r;
}

}  // namespace stage_mass
}  // namespace libopt
