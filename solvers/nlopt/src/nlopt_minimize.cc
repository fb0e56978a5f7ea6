// NLopt through its C API: result codes instead of the C++ API's exceptions,
// so every outcome maps to a Status in one place.
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>

#include <nlopt.h>

#include "libopt/solvers/nlopt_minimize.h"

namespace libopt {
namespace {

// State shared by the C callbacks of one run.
struct Run {
  const NloptOptions* options = nullptr;
  nlopt_opt opt = nullptr;
  int evaluations = 0;
  std::exception_ptr error;     // a user function threw
  std::string non_finite;       // name of a function that returned NaN/Inf
};

struct Callback {
  Run* run;
  const SmoothFunction* function;
  std::string name;
  bool is_objective;
};

double evaluate(unsigned n, const double* x, double* gradient, void* data) {
  auto* cb = static_cast<Callback*>(data);
  Run& run = *cb->run;
  if (run.error || !run.non_finite.empty()) return 0.0;  // stopping already
  try {
    const Eigen::Map<const Eigen::VectorXd> xm(x, n);
    const Eigen::VectorXd xv = xm;
    Eigen::VectorXd g;
    if (gradient) g = Eigen::VectorXd::Zero(n);
    const double f = (*cb->function)(xv, gradient ? &g : nullptr);
    bool finite = std::isfinite(f);
    if (gradient) {
      if (g.size() != static_cast<Eigen::Index>(n)) {
        throw std::logic_error("function '" + cb->name + "' returned a gradient of size " +
                               std::to_string(g.size()) + " for " + std::to_string(n) + " variables");
      }
      finite = finite && g.allFinite();
      Eigen::Map<Eigen::VectorXd>(gradient, n) = g;
    }
    if (!finite) {
      run.non_finite = cb->name;
      nlopt_force_stop(run.opt);
      return 0.0;
    }
    if (cb->is_objective) {
      ++run.evaluations;
      if (run.options->log) {
        std::ostringstream s;
        s << "nlopt evaluation " << run.evaluations << ": f = " << f;
        run.options->log(LogLevel::kDebug, s.str());
      }
    }
    return f;
  } catch (...) {
    run.error = std::current_exception();
    nlopt_force_stop(run.opt);
    return 0.0;
  }
}

nlopt_algorithm to_nlopt(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::kSlsqp: return NLOPT_LD_SLSQP;
    case NloptAlgorithm::kAugLagLbfgs:
    case NloptAlgorithm::kAugLagMma: return NLOPT_AUGLAG;
    case NloptAlgorithm::kMma: return NLOPT_LD_MMA;
  }
  return NLOPT_LD_SLSQP;
}

void set_stopping(nlopt_opt opt, const NloptOptions& o) {
  nlopt_set_ftol_rel(opt, o.ftol_rel);
  nlopt_set_ftol_abs(opt, o.ftol_abs);
  nlopt_set_xtol_rel(opt, o.xtol_rel);
  if (o.xtol_abs > 0) nlopt_set_xtol_abs1(opt, o.xtol_abs);
  nlopt_set_maxeval(opt, o.max_evaluations);
  if (o.max_time_s > 0) nlopt_set_maxtime(opt, o.max_time_s);
}

// Malformed problem or start: the message, else empty.
std::string problem_error(const NloptProblem& p, const Eigen::VectorXd& x0, const NloptOptions& o) {
  const Eigen::Index n = x0.size();
  if (n == 0) return "x0 is empty: give at least one variable";
  if (!x0.allFinite()) return "x0 has a NaN or Inf entry";
  if (!p.objective) return "no objective function";
  if (p.lower.size() != 0 && p.lower.size() != n) {
    return "lower bounds have " + std::to_string(p.lower.size()) + " entries for " +
           std::to_string(n) + " variables";
  }
  if (p.upper.size() != 0 && p.upper.size() != n) {
    return "upper bounds have " + std::to_string(p.upper.size()) + " entries for " +
           std::to_string(n) + " variables";
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = p.lower.size() ? p.lower[i] : -HUGE_VAL;
    const double hi = p.upper.size() ? p.upper[i] : HUGE_VAL;
    if (std::isnan(lo) || std::isnan(hi) || lo > hi) {
      return "bounds of variable " + std::to_string(i) + " are empty or NaN";
    }
    if (x0[i] < lo || x0[i] > hi) return "x0[" + std::to_string(i) + "] lies outside its bounds";
  }
  for (const auto* list : {&p.equalities, &p.inequalities}) {
    for (const NloptConstraint& c : *list) {
      if (!c.function) return "constraint '" + c.name + "' has no function";
      if (!(std::isfinite(c.tolerance) && c.tolerance >= 0)) {
        return "constraint '" + c.name + "' has a tolerance that is negative or not finite";
      }
    }
  }
  if (o.algorithm == NloptAlgorithm::kMma && !p.equalities.empty()) {
    return "algorithm mma takes no equality constraints: use slsqp, auglag_lbfgs or auglag_mma";
  }
  return "";
}

// Largest violation of constraints and bounds at x, and its name.
double max_violation(const NloptProblem& p, const Eigen::VectorXd& x, std::string* worst) {
  double v = 0;
  auto note = [&](double value, const std::string& name) {
    if (value > v) {
      v = value;
      *worst = name;
    }
  };
  for (const NloptConstraint& c : p.equalities) note(std::fabs(c.function(x, nullptr)), c.name);
  for (const NloptConstraint& c : p.inequalities) note(c.function(x, nullptr), c.name);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (p.lower.size()) note(p.lower[i] - x[i], "lower bound of x[" + std::to_string(i) + "]");
    if (p.upper.size()) note(x[i] - p.upper[i], "upper bound of x[" + std::to_string(i) + "]");
  }
  return v;
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using OptPtr = std::unique_ptr<std::remove_pointer<nlopt_opt>::type, OptDeleter>;

}  // namespace

NloptResult nlopt_minimize(const NloptProblem& problem, const Eigen::VectorXd& x0,
                           const NloptOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  NloptResult result;
  result.x = x0;
  NloptSummary& s = result.summary;
  s.algorithm = to_string(options.algorithm);
  s.nlopt_result = "NOT_RUN";
  std::string why;
  if (!options.validate(&why)) {
    s.status = Status::kInvalidInput;
    s.message = "invalid NLopt options: " + why;
    return result;
  }
  why = problem_error(problem, x0, options);
  if (!why.empty()) {
    s.status = Status::kInvalidInput;
    s.message = "invalid problem: " + why;
    return result;
  }
  const unsigned n = static_cast<unsigned>(x0.size());
  OptPtr opt(nlopt_create(to_nlopt(options.algorithm), n));
  if (!opt) {
    s.status = Status::kSolverFailure;
    s.message = "NLopt could not create the optimiser";
    return result;
  }
  Run run;
  run.options = &options;
  run.opt = opt.get();
  set_stopping(opt.get(), options);
  if (options.algorithm == NloptAlgorithm::kAugLagLbfgs || options.algorithm == NloptAlgorithm::kAugLagMma) {
    OptPtr local(nlopt_create(
        options.algorithm == NloptAlgorithm::kAugLagLbfgs ? NLOPT_LD_LBFGS : NLOPT_LD_MMA, n));
    set_stopping(local.get(), options);
    nlopt_set_local_optimizer(opt.get(), local.get());  // NLopt copies it
  }
  if (problem.lower.size()) nlopt_set_lower_bounds(opt.get(), problem.lower.data());
  if (problem.upper.size()) nlopt_set_upper_bounds(opt.get(), problem.upper.data());

  // Callback records must outlive the run and keep their addresses.
  std::vector<Callback> callbacks;
  callbacks.reserve(1 + problem.equalities.size() + problem.inequalities.size());
  callbacks.push_back({&run, &problem.objective, "objective", true});
  nlopt_result setup = nlopt_set_min_objective(opt.get(), evaluate, &callbacks.back());
  for (const NloptConstraint& c : problem.equalities) {
    callbacks.push_back({&run, &c.function, c.name, false});
    if (setup > 0) setup = nlopt_add_equality_constraint(opt.get(), evaluate, &callbacks.back(), c.tolerance);
  }
  for (const NloptConstraint& c : problem.inequalities) {
    callbacks.push_back({&run, &c.function, c.name, false});
    if (setup > 0) setup = nlopt_add_inequality_constraint(opt.get(), evaluate, &callbacks.back(), c.tolerance);
  }
  if (setup < 0) {
    s.status = Status::kInvalidInput;
    s.nlopt_result = nlopt_result_to_string(setup);
    s.message = "NLopt rejected the problem set-up (" + s.nlopt_result + ")";
    return result;
  }

  std::vector<double> x(x0.data(), x0.data() + n);
  double f = 0;
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
  s.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (run.error) std::rethrow_exception(run.error);
  s.nlopt_result = nlopt_result_to_string(code);
  s.evaluations = run.evaluations;
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  if (!run.non_finite.empty()) {
    s.status = Status::kNanDetected;
    s.message = "function '" + run.non_finite + "' returned NaN or Inf";
    return result;
  }
  s.objective = problem.objective(result.x, nullptr);
  s.max_constraint_violation = max_violation(problem, result.x, &s.worst_constraint);
  const bool feasible = s.max_constraint_violation <= options.feasibility_tolerance;
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      if (feasible) {
        s.status = Status::kConverged;
      } else {
        s.status = Status::kInfeasible;
        s.message = "stopped at a point violating '" + s.worst_constraint + "' by " +
                    std::to_string(s.max_constraint_violation);
      }
      break;
    case NLOPT_MAXEVAL_REACHED:
      s.status = Status::kMaxIterations;
      s.message = "evaluation limit " + std::to_string(options.max_evaluations) + " reached";
      break;
    case NLOPT_MAXTIME_REACHED:
      s.status = Status::kMaxIterations;
      s.message = "time limit reached";
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      s.status = Status::kSolverFailure;
      s.message = std::string("NLopt stopped: roundoff limited progress (the point is ") +
                  (feasible ? "feasible" : "infeasible") + "); loosen ftol_rel/xtol_rel";
      break;
    case NLOPT_INVALID_ARGS:
      s.status = Status::kInvalidInput;
      s.message = "NLopt rejected the arguments";
      break;
    default:
      s.status = Status::kSolverFailure;
      s.message = std::string("NLopt failed (") + s.nlopt_result + ")";
      break;
  }
  return result;
}

}  // namespace libopt
