#include "ipopt_adapter.h"

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <sstream>
#include <utility>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpJournalist.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace libopt::direct_internal {

namespace {

// Ipopt's output, line by line, to the caller's log callback.
class LogJournal final : public Ipopt::Journal {
 public:
  LogJournal(LogCallback log, Ipopt::EJournalLevel level)
      : Ipopt::Journal("libopt_log", level), log_(std::move(log)) {}
  ~LogJournal() override { flush_partial(); }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    append(str);
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat,
                  va_list ap) override {
    va_list copy;
    va_copy(copy, ap);
    const int size = std::vsnprintf(nullptr, 0, pformat, copy);
    va_end(copy);
    if (size < 0) return;
    std::vector<char> buf(static_cast<size_t>(size) + 1);
    std::vsnprintf(buf.data(), buf.size(), pformat, ap);
    append(buf.data());
  }
  void FlushBufferImpl() override {}

 private:
  void append(const char* s) {
    pending_ += s;
    size_t pos;
    while ((pos = pending_.find('\n')) != std::string::npos) {
      log_if(log_, LogLevel::kInfo, pending_.substr(0, pos));
      pending_.erase(0, pos + 1);
    }
  }
  void flush_partial() {
    if (!pending_.empty()) log_if(log_, LogLevel::kInfo, pending_);
    pending_.clear();
  }
  LogCallback log_;
  std::string pending_;
};

// The TNLP view of a Transcription; holds the per-solve memory.
class TranscriptionTnlp final : public Ipopt::TNLP {
 public:
  TranscriptionTnlp(const Transcription& nlp, const Eigen::VectorXd& start, EvaluationPools* pools,
                    const WarmStart* warm, IpoptRun* run)
      : nlp_(nlp), start_(start), warm_(warm), run_(run) {
    ws_.pool = pools ? &pools->first : nullptr;
    scratch_.pool = pools ? &pools->hessian : nullptr;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = nlp_.jacobian_nonzeros();
    nnz_h_lag = nlp_.hessian_nonzeros();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    nlp_.bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override {
    if ((init_z || init_lambda) && !warm_) return false;
    if (init_x) std::copy(start_.data(), start_.data() + n, x);
    if (init_z) {
      std::copy(warm_->z_lower.data(), warm_->z_lower.data() + n, z_l);
      std::copy(warm_->z_upper.data(), warm_->z_upper.data() + n, z_u);
    }
    if (init_lambda) std::copy(warm_->lambda.data(), warm_->lambda.data() + m, lambda);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    return note(timed([&] { return nlp_.objective(x, fresh(new_x), &f); }));
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad) override {
    return note(timed([&] { return nlp_.objective_gradient(x, fresh(new_x), grad); }));
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
              Ipopt::Number* g) override {
    return note(timed([&] { return nlp_.constraints(x, fresh(new_x), g); }));
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                  Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
                  Ipopt::Number* values) override {
    if (!values) {
      nlp_.jacobian_structure(rows, cols);
      return true;
    }
    return note(timed([&] { return nlp_.jacobian_values(x, fresh(new_x), values); }));
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
              Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!values) {
      nlp_.hessian_structure(rows, cols);
      return true;
    }
    if (new_x) ws_.valid = false;
    const bool ok =
        timed([&] { return nlp_.hessian_values(x, obj_factor, lambda, values, &scratch_); });
    if (!ok && guard([&] { return nlp_.evaluate_first(x, &ws_); })) run_->hessian_failed = true;
    return ok;
  }
  // Keeps the first place a function was not finite, for the message.
  bool note(bool ok) {
    if (!ok && run_->non_finite.empty() && !ws_.non_finite.empty()) run_->non_finite = ws_.non_finite;
    return ok;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    run_->has_solution = x != nullptr;
    if (x) run_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (lambda) run_->lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    else run_->lambda = Eigen::VectorXd::Zero(m);
    if (z_l) run_->z_lower = Eigen::Map<const Eigen::VectorXd>(z_l, n);
    else run_->z_lower = Eigen::VectorXd::Zero(n);
    if (z_u) run_->z_upper = Eigen::Map<const Eigen::VectorXd>(z_u, n);
    else run_->z_upper = Eigen::VectorXd::Zero(n);
    run_->objective = obj_value;
  }

  const std::string& exception_message() const { return exception_; }

 private:
  Workspace* fresh(bool new_x) {
    if (new_x) ws_.valid = false;
    return &ws_;
  }
  // guard(f), its wall time added to the run's evaluation time (two clock
  // reads per callback: noise against even the cheapest evaluation).
  template <class F>
  bool timed(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = guard(std::forward<F>(f));
    run_->evaluation_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return ok;
  }
  template <class F>
  bool guard(F&& f) {
    try {
      return f();
    } catch (const std::exception& e) {
      exception_ = e.what();
      return false;
    }
  }

  const Transcription& nlp_;
  const Eigen::VectorXd& start_;
  const WarmStart* warm_;
  IpoptRun* run_;
  Workspace ws_;
  HessianScratch scratch_;
  std::string exception_;
};

struct Mapped {
  Status status;
  const char* name;
  const char* message;
};

Mapped map_status(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded: return {Status::kConverged, "solve_succeeded", "optimal solution found"};
    case Solved_To_Acceptable_Level:
      return {Status::kConverged, "solved_to_acceptable_level",
              "solved to Ipopt's acceptable tolerances (not the requested ones)"};
    case Infeasible_Problem_Detected:
      return {Status::kInfeasible, "infeasible_problem_detected",
              "Ipopt converged to a point of locally minimal infeasibility: the constraints "
              "and bounds admit no point near it"};
    case Search_Direction_Becomes_Too_Small:
      return {Status::kStepUnderflow, "search_direction_becomes_too_small",
              "search direction became too small before convergence"};
    case Diverging_Iterates:
      return {Status::kSolverFailure, "diverging_iterates",
              "iterates diverged (unbounded problem or missing bounds?)"};
    case User_Requested_Stop:
      return {Status::kUserAbort, "user_requested_stop", "stopped on request"};
    case Feasible_Point_Found:
      return {Status::kSolverFailure, "feasible_point_found", "only a feasible point was found"};
    case Maximum_Iterations_Exceeded:
      return {Status::kMaxIterations, "maximum_iterations_exceeded",
              "iteration limit reached before convergence"};
    case Restoration_Failed:
      return {Status::kInfeasible, "restoration_failed",
              "the feasibility restoration failed: the constraints are (locally) infeasible "
              "or badly scaled"};
    case Error_In_Step_Computation:
      return {Status::kSolverFailure, "error_in_step_computation",
              "the linear solver could not compute a step"};
    case Maximum_CpuTime_Exceeded:
      return {Status::kMaxIterations, "maximum_cputime_exceeded", "CPU time limit reached"};
    case Not_Enough_Degrees_Of_Freedom:
      return {Status::kInvalidInput, "not_enough_degrees_of_freedom",
              "more equality constraints than free variables"};
    case Invalid_Problem_Definition:
      return {Status::kInvalidInput, "invalid_problem_definition",
              "Ipopt rejected the problem definition"};
    case Invalid_Option:
      return {Status::kInvalidInput, "invalid_option", "Ipopt rejected an option"};
    case Invalid_Number_Detected:
      return {Status::kNanDetected, "invalid_number_detected",
              "a problem function returned NaN or Inf where Ipopt could not step back"};
    case Unrecoverable_Exception:
      return {Status::kSolverFailure, "unrecoverable_exception", "Ipopt raised an exception"};
    case NonIpopt_Exception_Thrown:
      return {Status::kEvaluationFailure, "nonipopt_exception_thrown",
              "a problem function threw an exception"};
    case Insufficient_Memory:
      return {Status::kSolverFailure, "insufficient_memory", "out of memory"};
    case Internal_Error: return {Status::kSolverFailure, "internal_error", "Ipopt internal error"};
  }
  return {Status::kSolverFailure, "unknown", "unknown Ipopt return code"};
}

// One Ipopt solve (run_ipopt without its timer).
IpoptRun run_ipopt_untimed(const Transcription& nlp, const Eigen::VectorXd& start,
                           const DirectOptions& options, EvaluationPools* pools, const WarmStart* warm) {
  IpoptRun run;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  if (options.log && options.print_level > 0) {
    Ipopt::SmartPtr<Ipopt::Journal> journal = new LogJournal(
        options.log, static_cast<Ipopt::EJournalLevel>(std::min(options.print_level, 12)));
    app->Jnlst()->AddJournal(journal);
  }
  Ipopt::SmartPtr<Ipopt::OptionsList> opt = app->Options();
  opt->SetStringValue("sb", "yes");
  opt->SetIntegerValue("print_level", 0);
  opt->SetNumericValue("tol", options.tolerance);
  opt->SetNumericValue("constr_viol_tol", options.tolerance);
  opt->SetIntegerValue("max_iter", options.max_iterations);
  opt->SetStringValue("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
  opt->SetStringValue("mu_strategy", "adaptive");
  if (options.max_barrier_parameter > 0) opt->SetNumericValue("mu_max", options.max_barrier_parameter);
  opt->SetIntegerValue("mumps_mem_percent", 100);
  // Ipopt's default is at least one iterative-refinement step per linear
  // solve (a MUMPS solve each); the residual test (residual_ratio_max)
  // still asks for steps whenever the solve is not accurate enough, so the
  // step quality is unchanged. (MUMPS's own scaling stays on: without it
  // the VLS solves take more iterations and longer factorizations.)
  opt->SetIntegerValue("min_refinement_steps", 0);
  // When the KKT matrix has the wrong inertia, Ipopt raises the Hessian's
  // regularisation δ_w by this factor per trial factorisation (default 8)
  // and, once one works, lowers it by 1/3 per iteration. An 8× step can
  // overshoot the δ_w needed by up to 8×, and the damped steps that follow
  // cost iterations while it decays: on the five-phase 3-D ascent 38
  // iterations became 31 with 3 (the orbit transfer 28 → 25, the other
  // benchmark cases unchanged; 2 gave 25 there, with 1.5 it did not finish
  // within 60 s, so 3 keeps a margin; benchmarks/README.md).
  opt->SetNumericValue("perturb_inc_fact", 3.0);
  if (warm) {
    // From the interpolated solution of the previous mesh: its multipliers
    // instead of a least-squares estimate (a factorization saved), and a
    // small barrier parameter so that the start is not pushed away from
    // the active bounds it already satisfies.
    opt->SetStringValue("warm_start_init_point", "yes");
    opt->SetNumericValue("warm_start_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_bound_frac", 1e-9);
    opt->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opt->SetNumericValue("warm_start_slack_bound_frac", 1e-9);
    opt->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    opt->SetNumericValue("mu_init", 1e-7);
  }
  // The caller's Ipopt options by name, last: they override the above.
  // Ipopt refuses unknown names and out-of-range values (false), which is
  // reported as invalid input naming the option.
  std::string refused;
  for (const auto& [name, value] : options.ipopt_string_options)
    if (!opt->SetStringValue(name, value)) refused = name + " = \"" + value + "\"";
  for (const auto& [name, value] : options.ipopt_numeric_options)
    if (!opt->SetNumericValue(name, value)) refused = name + " = " + std::to_string(value);
  for (const auto& [name, value] : options.ipopt_integer_options)
    if (!opt->SetIntegerValue(name, value)) refused = name + " = " + std::to_string(value);
  if (!refused.empty()) {
    run.status = Status::kInvalidInput;
    run.ipopt_status = "invalid_option";
    run.message = "Ipopt refused the option " + refused + " (unknown name, wrong type or out of range)";
    return run;
  }
  std::istringstream no_options_file;
  Ipopt::ApplicationReturnStatus status = app->Initialize(no_options_file);
  if (status != Ipopt::Solve_Succeeded) {
    const Mapped m = map_status(status);
    run.status = Status::kSolverFailure;
    run.ipopt_status = m.name;
    run.message = std::string("Ipopt initialisation failed: ") + m.message;
    return run;
  }
  Ipopt::SmartPtr<TranscriptionTnlp> tnlp = new TranscriptionTnlp(nlp, start, pools, warm, &run);
  status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  const Mapped m = map_status(status);
  run.status = m.status;
  run.ipopt_status = m.name;
  run.message = m.message;
  if (!tnlp->exception_message().empty())
    run.message += " (a problem function threw: " + tnlp->exception_message() + ")";
  if (!run.non_finite.empty()) run.message += " (first at " + run.non_finite + ")";
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) {
    run.iterations = stats->IterationCount();
    Ipopt::Index obj = 0, con = 0, grad = 0, jac = 0, hess = 0;
    stats->NumberOfEvaluations(obj, con, grad, jac, hess);
    run.constraint_evaluations = con;
    run.jacobian_evaluations = jac;
    run.hessian_evaluations = hess;
  }
  return run;
}

}  // namespace

IpoptRun run_ipopt(const Transcription& nlp, const Eigen::VectorXd& start, const DirectOptions& options,
                   EvaluationPools* pools, const WarmStart* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  IpoptRun run = run_ipopt_untimed(nlp, start, options, pools, warm);
  run.ipopt_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
                     run.evaluation_time_s;
  return run;
}

}  // namespace libopt::direct_internal
