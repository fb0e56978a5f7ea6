#include "libopt/solvers/ode_integrator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace libopt {
namespace {

// Everything the C callbacks need, owned by one integrate() call.
struct CallbackData {
  const OdeRhs* rhs = nullptr;
  Eigen::VectorXd x, dxdt;
  bool nan_detected = false;
  bool wrong_size = false;
  bool rhs_refused = false;  // f returned false at least once
  double failure_time = 0;
  std::exception_ptr exception;
  std::string solver_messages;  // CVODES' errors (and its first warning), oldest first
  bool warned = false;
};

int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  const Eigen::Index n = data->x.size();
  data->x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n);
  data->dxdt.setZero(n);
  bool ok = false;
  try {
    ok = (*data->rhs)(t, data->x, data->dxdt);
  } catch (...) {
    // Never let an exception cross the C library; rethrown after cleanup.
    data->exception = std::current_exception();
    return -1;
  }
  if (data->dxdt.size() != n) {
    data->wrong_size = true;
    data->failure_time = t;
    return -1;
  }
  if (!ok) {
    data->rhs_refused = true;
    data->failure_time = t;
    return 1;  // recoverable: CVODES retries with a smaller step
  }
  if (!data->dxdt.allFinite()) {
    data->nan_detected = true;
    data->failure_time = t;
    return -1;
  }
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), n) = data->dxdt;
  return 0;
}

void error_callback(int error_code, const char* module, const char* function, char* msg,
                    void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  std::string line = std::string(module ? module : "CVODES") + "/" +
                     (function ? function : "?") + ": " + (msg ? msg : "");
  if (error_code == CV_WARNING) {
    // CVODES repeats its step-size warnings up to ten times; one tells the story.
    if (data->warned) return;
    data->warned = true;
    line = "warning: " + line;
  }
  if (!data->solver_messages.empty()) data->solver_messages += "; ";
  data->solver_messages += line;
}

// Owns the SUNDIALS objects of one integration (freed in reverse order).
struct CvodesSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* memory = nullptr;

  ~CvodesSession() {
    if (memory) CVodeFree(&memory);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

OdeResult invalid(const std::string& message) {
  OdeResult result;
  result.status = Status::kInvalidInput;
  result.message = "integrate: " + message;
  return result;
}

std::string check_input(const OdeRhs& rhs, double t0, const Eigen::VectorXd& x0,
                        const std::vector<double>& output_times, const OdeOptions& options) {
  std::string why;
  if (!options.validate(&why)) return "invalid options: " + why;
  if (!rhs) return "the right-hand side is empty";
  if (x0.size() == 0) return "the initial state is empty";
  if (!x0.allFinite()) return "the initial state contains NaN or Inf";
  if (!std::isfinite(t0)) return "t0 must be finite";
  if (output_times.empty()) return "output_times is empty; give at least one time";
  const double direction = output_times.back() >= t0 ? 1.0 : -1.0;
  double previous = t0;
  for (std::size_t i = 0; i < output_times.size(); ++i) {
    const double t = output_times[i];
    if (!std::isfinite(t)) return "output_times[" + std::to_string(i) + "] is not finite";
    const bool first_at_t0 = i == 0 && t == t0;
    if (!first_at_t0 && !(direction * (t - previous) > 0)) {
      return "output_times must be strictly monotone and on one side of t0 (entry " +
             std::to_string(i) + ")";
    }
    previous = t;
  }
  return "";
}

}  // namespace

bool OdeOptions::validate(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (!(rtol > 0 && rtol < 1)) return fail("rtol must lie in (0, 1)");
  if (!(atol > 0 && std::isfinite(atol))) return fail("atol must be positive and finite");
  if (max_steps < 1) return fail("max_steps must be at least 1");
  if (!(max_step >= 0 && std::isfinite(max_step))) return fail("max_step must be >= 0 (0: no limit)");
  for (double d : discontinuities)
    if (!std::isfinite(d)) return fail("discontinuities must be finite");
  return true;
}

std::string OdeResult::brief_report() const {
  std::ostringstream s;
  s << "ODE " << to_string(status) << ": " << steps << " steps, " << rhs_evaluations
    << " f evaluations";
  if (!times.empty()) s << ", reached t = " << times.back();
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

OdeResult integrate(const OdeRhs& rhs, double t0, const Eigen::VectorXd& x0,
                    const std::vector<double>& output_times, const OdeOptions& options) {
  if (const std::string why = check_input(rhs, t0, x0, output_times, options); !why.empty())
    return invalid(why);

  OdeResult result;
  result.times.reserve(output_times.size());
  result.states.reserve(output_times.size());
  const double t_end = output_times.back();
  const double direction = t_end >= t0 ? 1.0 : -1.0;
  const auto n = static_cast<sunindextype>(x0.size());

  // Breakpoints inside (t0, t_end), in the direction of integration. Ones
  // within round-off of an end, of each other or of an output time would
  // leave CVODES an interval too short to step (CV_TOO_CLOSE): a
  // breakpoint that close to a time already stopped at is that time.
  const double tiny = 1e-12 * std::max({1.0, std::abs(t0), std::abs(t_end)});
  std::vector<double> breaks;
  for (double d : options.discontinuities)
    if (direction * (d - t0) > tiny && direction * (t_end - d) > tiny) breaks.push_back(d);
  std::sort(breaks.begin(), breaks.end(),
            [direction](double a, double b) { return direction * a < direction * b; });
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [tiny](double a, double b) { return std::abs(a - b) <= tiny; }),
               breaks.end());
  for (double& b : breaks)
    for (double out : output_times)
      if (std::abs(out - b) <= tiny) b = out;

  CallbackData data;
  data.rhs = &rhs;
  data.x.resize(x0.size());
  CvodesSession cv;
  auto setup_failed = [&](const char* what) {
    result.status = Status::kIntegratorFailure;
    result.message = std::string("CVODES setup failed: ") + what +
                     (data.solver_messages.empty() ? "" : " (" + data.solver_messages + ")");
    return result;
  };
  if (SUNContext_Create(nullptr, &cv.context) != 0) return setup_failed("SUNContext_Create");
  cv.y = N_VNew_Serial(n, cv.context);
  if (!cv.y) return setup_failed("N_VNew_Serial");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(cv.y), n) = x0;
  cv.memory = CVodeCreate(options.stiff ? CV_BDF : CV_ADAMS, cv.context);
  if (!cv.memory) return setup_failed("CVodeCreate");
  CVodeSetErrHandlerFn(cv.memory, error_callback, &data);
  if (CVodeInit(cv.memory, rhs_callback, t0, cv.y) != CV_SUCCESS) return setup_failed("CVodeInit");
  if (CVodeSetUserData(cv.memory, &data) != CV_SUCCESS ||
      CVodeSStolerances(cv.memory, options.rtol, options.atol) != CV_SUCCESS)
    return setup_failed("tolerances");
  if (options.max_step > 0 && CVodeSetMaxStep(cv.memory, options.max_step) != CV_SUCCESS)
    return setup_failed("CVodeSetMaxStep");
  cv.jacobian = SUNDenseMatrix(n, n, cv.context);
  cv.linear_solver = cv.jacobian ? SUNLinSol_Dense(cv.y, cv.jacobian, cv.context) : nullptr;
  if (!cv.linear_solver ||
      CVodeSetLinearSolver(cv.memory, cv.linear_solver, cv.jacobian) != CV_SUCCESS)
    return setup_failed("dense linear solver");

  // CVODES counts steps per CVode() call and resets counters on a restart;
  // keep the totals here so max_steps bounds the whole integration.
  long steps_done = 0, rhs_done = 0;
  auto collect_stats = [&]() {
    long nst = 0, nfe = 0, nfels = 0;
    CVodeGetNumSteps(cv.memory, &nst);
    CVodeGetNumRhsEvals(cv.memory, &nfe);
    CVodeGetNumLinRhsEvals(cv.memory, &nfels);
    return std::make_pair(nst, nfe + nfels);
  };

  double t_current = t0;
  std::size_t next_break = 0;
  // Interpolates to `target` without stepping past the next breakpoint (or the
  // end: f may be undefined beyond it).
  auto advance_to = [&](double target) -> int {
    const double stop = next_break < breaks.size() ? breaks[next_break] : t_end;
    CVodeSetStopTime(cv.memory, stop);
    const long remaining = options.max_steps - steps_done - collect_stats().first;
    if (remaining <= 0) return CV_TOO_MUCH_WORK;
    CVodeSetMaxNumSteps(cv.memory, remaining);
    realtype t_reached = t_current;
    const int flag = CVode(cv.memory, target, cv.y, &t_reached, CV_NORMAL);
    if (flag >= 0) t_current = target;
    return flag;
  };
  auto fail = [&](int flag) {
    const auto [nst, nfe] = collect_stats();
    result.steps = steps_done + nst;
    result.rhs_evaluations = rhs_done + nfe;
    std::ostringstream m;
    if (data.nan_detected) {
      result.status = Status::kNanDetected;
      m << "the right-hand side returned NaN or Inf at t = " << data.failure_time;
    } else if (data.wrong_size) {
      result.status = Status::kInvalidInput;
      m << "the right-hand side resized dxdt (must keep size " << n << ") at t = "
        << data.failure_time;
    } else if (flag == CV_TOO_MUCH_WORK) {
      result.status = Status::kIntegratorFailure;
      m << "max_steps = " << options.max_steps << " reached near t = " << t_current
        << " before t = " << t_end << "; raise max_steps or loosen the tolerances";
    } else {
      result.status = Status::kIntegratorFailure;
      m << "CVODES stopped with flag " << flag << " (" << CVodeGetReturnFlagName(flag)
        << ") after t = " << t_current;
    }
    if (data.rhs_refused)
      m << "; the right-hand side could not be evaluated at t = " << data.failure_time;
    if (!data.solver_messages.empty()) m << " [" << data.solver_messages << "]";
    result.message = m.str();
    return result;
  };

  for (double target : output_times) {
    if (target == t0) {
      result.times.push_back(t0);
      result.states.push_back(x0);
      continue;
    }
    // Stop at every breakpoint before the target and restart there, so no
    // step straddles a kink of f.
    while (next_break < breaks.size() && direction * (target - breaks[next_break]) >= 0) {
      const double stop = breaks[next_break];
      const int flag = advance_to(stop);
      ++next_break;
      if (data.exception) std::rethrow_exception(data.exception);
      if (flag < 0) return fail(flag);
      const auto [nst, nfe] = collect_stats();
      steps_done += nst;
      rhs_done += nfe;
      if (CVodeReInit(cv.memory, stop, cv.y) != CV_SUCCESS) return fail(CV_ILL_INPUT);
      if (stop == target) break;
    }
    if (std::abs(t_current - target) > tiny) {
      const int flag = advance_to(target);
      if (data.exception) std::rethrow_exception(data.exception);
      if (flag < 0) return fail(flag);
    }
    result.times.push_back(target);
    result.states.push_back(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(cv.y), n));
  }
  const auto [nst, nfe] = collect_stats();
  result.steps = steps_done + nst;
  result.rhs_evaluations = rhs_done + nfe;
  result.status = Status::kConverged;
  return result;
}

}  // namespace libopt
