#include "segment_integrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace libopt::shooting {
namespace {

// Smallest CVODES step, relative to the segment length. Far below any step
// a smooth segment needs at rtol = 1e-15, it stops CVODES from creeping
// towards a singularity or the edge of the rhs' domain until t + h = t.
constexpr double kMinStepFraction = 1e-13;

std::string format_double(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

// Everything the C callbacks of one segment integration need.
struct CallbackData {
  const Mpbvp* problem = nullptr;
  int phase = 0;
  const Eigen::VectorXd* parameters = nullptr;
  int d = 0, np = 0;
  double bound = 0.0;
  Eigen::VectorXd F;
  // Copies of CVODES' vectors in Eigen-owned (aligned) storage, so that
  // Eigen's vectorised kernels never depend on where malloc put the
  // N_Vector data: the bits of a result must not vary between runs.
  Eigen::VectorXd y, s, sdot;
  // ∂F/∂y, ∂F/∂P at (cache_tau, cache_y): the Jacobian callback and the
  // sensitivity right-hand side are often called at the same point.
  bool cache_valid = false;
  double cache_tau = 0.0;
  Eigen::VectorXd cache_y;
  Eigen::MatrixXd dF_dy, dF_dp;
  std::string rhs_error;
  // The most recent callback outcome; its failure explains a CVODES failure.
  bool last_failed = false;
  Status failure_status = Status::kSolverFailure;
  std::string failure_why;
  double failure_tau = 0.0;
  std::string cvodes_messages;
  bool warned = false;
  std::int64_t rhs_evaluations = 0;

  bool fail(Status status, double tau, std::string why) {
    last_failed = true;
    failure_status = status;
    failure_tau = tau;
    failure_why = std::move(why);
    return false;
  }

  // Mpbvp::rhs returned false: NaN/Inf if its message says so (as
  // libopt::newton classifies it), else an evaluation failure.
  bool refused(double tau) {
    const Status status = rhs_error.find("NaN") != std::string::npos ? Status::kNanDetected
                                                                      : Status::kEvaluationFailure;
    return fail(status, tau, "the problem's right-hand side failed: " + rhs_error);
  }

  // Blow-up and NaN checks of a state.
  bool check_state(double tau, const Eigen::Ref<const Eigen::VectorXd>& y) {
    for (int i = 0; i < d; ++i) {
      if (!std::isfinite(y(i)))
        return fail(Status::kNanDetected, tau,
                    "the state is NaN/Inf in " + problem->component_name(phase, i));
    }
    Eigen::Index worst = 0;
    const double norm = y.cwiseAbs().maxCoeff(&worst);
    if (norm > bound)
      return fail(Status::kSegmentBlowUp, tau,
                  "|" + problem->component_name(phase, static_cast<int>(worst)) +
                      "| = " + format_double(norm) + " exceeds blow_up_bound = " +
                      format_double(bound));
    return true;
  }

  bool value(double tau, const Eigen::VectorXd& y) {
    if (!check_state(tau, y)) return false;
    ++rhs_evaluations;
    rhs_error.clear();
    if (!problem->rhs(phase, tau, y, *parameters, F, nullptr, nullptr, &rhs_error))
      return refused(tau);
    if (F.size() != d)
      return fail(Status::kSolverFailure, tau,
                  "the problem's right-hand side returned " + std::to_string(F.size()) +
                      " components for " + std::to_string(d));
    for (int i = 0; i < d; ++i)
      if (!std::isfinite(F(i)))
        return fail(Status::kNanDetected, tau,
                    "the right-hand side is NaN/Inf in " + problem->component_name(phase, i));
    last_failed = false;
    return true;
  }

  bool derivatives(double tau, const Eigen::VectorXd& y) {
    if (cache_valid && tau == cache_tau && y == cache_y) {
      last_failed = false;
      return true;
    }
    cache_valid = false;
    if (!check_state(tau, y)) return false;
    ++rhs_evaluations;
    rhs_error.clear();
    if (!problem->rhs(phase, tau, y, *parameters, F, &dF_dy, np > 0 ? &dF_dp : nullptr,
                      &rhs_error))
      return refused(tau);
    if (F.size() != d || dF_dy.rows() != d || dF_dy.cols() != d ||
        (np > 0 && (dF_dp.rows() != d || dF_dp.cols() != np)))
      return fail(Status::kSolverFailure, tau,
                  "the problem's right-hand side returned derivatives of the wrong shape");
    if (!F.allFinite() || !dF_dy.allFinite() || (np > 0 && !dF_dp.allFinite()))
      return fail(Status::kNanDetected, tau, "the right-hand side or its derivatives are NaN/Inf");
    cache_valid = true;
    cache_tau = tau;
    cache_y = y;
    last_failed = false;
    return true;
  }
};

// Callback return codes: 0 success, > 0 recoverable (CVODES retries with a
// smaller step and gives up after repeated failures, or when the step would
// fall below the minimum step set in integrate()), < 0 fatal. A refused
// evaluation (Mpbvp::rhs false) or NaN/Inf is recoverable: it often comes
// from a trial point beyond the solution's domain, which a smaller step
// avoids. Passing the blow-up bound is fatal (no trial point of a bounded
// solution gets there; retrying near a singularity only grinds the step).
int failure_code(const CallbackData& data) {
  return data.failure_status == Status::kSegmentBlowUp ||
                 data.failure_status == Status::kSolverFailure
             ? -1
             : 1;
}

int rhs_callback(sunrealtype tau, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  try {
    data->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), data->d);
    if (!data->value(tau, data->y)) return failure_code(*data);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), data->d) = data->F;
    return 0;
  } catch (const std::exception& e) {
    data->fail(Status::kSolverFailure, tau, std::string("the right-hand side threw: ") + e.what());
  } catch (...) {
    data->fail(Status::kSolverFailure, tau, "the right-hand side threw an unknown exception");
  }
  return -1;
}

int jacobian_callback(sunrealtype tau, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user_data,
                      N_Vector, N_Vector, N_Vector) {
  auto* data = static_cast<CallbackData*>(user_data);
  try {
    data->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), data->d);
    if (!data->derivatives(tau, data->y)) return failure_code(*data);
    // SUNDenseMatrix stores its columns contiguously, like Eigen.
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(J), data->d, data->d) = data->dF_dy;
    return 0;
  } catch (const std::exception& e) {
    data->fail(Status::kSolverFailure, tau, std::string("the right-hand side threw: ") + e.what());
  } catch (...) {
    data->fail(Status::kSolverFailure, tau, "the right-hand side threw an unknown exception");
  }
  return -1;
}

// s_i' = ∂F/∂y s_i (+ ∂F/∂P_{i−d} for the parameter sensitivities).
int sensitivity_callback(int Ns, sunrealtype tau, N_Vector y, N_Vector /*ydot*/, N_Vector* yS,
                         N_Vector* ySdot, void* user_data, N_Vector, N_Vector) {
  auto* data = static_cast<CallbackData*>(user_data);
  try {
    const int d = data->d;
    data->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), d);
    if (!data->derivatives(tau, data->y)) return failure_code(*data);
    for (int i = 0; i < Ns; ++i) {
      data->s = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yS[i]), d);
      data->sdot.noalias() = data->dF_dy * data->s;
      if (i >= d) data->sdot += data->dF_dp.col(i - d);
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ySdot[i]), d) = data->sdot;
    }
    return 0;
  } catch (const std::exception& e) {
    data->fail(Status::kSolverFailure, tau, std::string("the right-hand side threw: ") + e.what());
  } catch (...) {
    data->fail(Status::kSolverFailure, tau, "the right-hand side threw an unknown exception");
  }
  return -1;
}

// CVODES' messages go into the outcome, never to stderr.
void error_callback(int error_code, const char* module, const char* function, char* msg,
                    void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  std::string line = std::string(module ? module : "CVODES") + "/" + (function ? function : "?") +
                     ": " + (msg ? msg : "");
  if (error_code == CV_WARNING) {
    if (data->warned) return;  // CVODES repeats its step-size warnings; one is enough
    data->warned = true;
    line = "warning: " + line;
  }
  if (!data->cvodes_messages.empty()) data->cvodes_messages += "; ";
  data->cvodes_messages += line;
}

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : std::to_string(flag);
  std::free(name);
  return s;
}

// Owns the SUNDIALS objects of one segment integration.
struct CvodesMemory {
  N_Vector y = nullptr;
  N_Vector* yS = nullptr;
  int num_sensitivities = 0;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* memory = nullptr;
  CvodesMemory() = default;
  CvodesMemory(const CvodesMemory&) = delete;
  CvodesMemory& operator=(const CvodesMemory&) = delete;
  ~CvodesMemory() {
    if (memory) CVodeFree(&memory);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (matrix) SUNMatDestroy(matrix);
    if (yS) N_VDestroyVectorArray(yS, num_sensitivities);
    if (y) N_VDestroy(y);
  }
};

}  // namespace

SegmentOutcome integrate(SUNContext context, const Mpbvp& problem, const SegmentRequest& request,
                         const ShootingOptions& options) {
  SegmentOutcome out;
  const int d = problem.dimension(request.phase);
  const int np = problem.num_parameters();
  out.tau_failure = request.tau_begin;
  auto failed = [&](Status status, std::string why) {
    out.status = status;
    out.why = std::move(why);
    return out;
  };
  if (!request.y_begin || request.y_begin->size() != d || !request.parameters ||
      request.parameters->size() != np || !(request.tau_end > request.tau_begin))
    return failed(Status::kInvalidInput, "segment request with wrong sizes or an empty τ-interval");
  if (!context) return failed(Status::kIntegratorFailure, "no SUNDIALS context (SUNContext_Create failed)");

  CallbackData data;
  data.problem = &problem;
  data.phase = request.phase;
  data.parameters = request.parameters;
  data.d = d;
  data.np = np;
  data.bound = options.blow_up_bound;
  if (!data.check_state(request.tau_begin, *request.y_begin))
    return failed(data.failure_status, "at the segment start: " + data.failure_why);

  CvodesMemory cv;
  auto setup_failed = [&](const char* what) {
    return failed(Status::kIntegratorFailure,
                  std::string("CVODES setup failed: ") + what +
                      (data.cvodes_messages.empty() ? "" : " (" + data.cvodes_messages + ")"));
  };
  cv.y = N_VNew_Serial(d, context);
  if (!cv.y) return setup_failed("N_VNew_Serial");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(cv.y), d) = *request.y_begin;
  cv.memory = CVodeCreate(options.integrator == ShootingIntegrator::kAdams ? CV_ADAMS : CV_BDF,
                          context);
  if (!cv.memory) return setup_failed("CVodeCreate");
  if (CVodeSetErrHandlerFn(cv.memory, error_callback, &data) != CV_SUCCESS)
    return setup_failed("CVodeSetErrHandlerFn");
  if (CVodeInit(cv.memory, rhs_callback, request.tau_begin, cv.y) != CV_SUCCESS)
    return setup_failed("CVodeInit");
  if (CVodeSetUserData(cv.memory, &data) != CV_SUCCESS ||
      CVodeSStolerances(cv.memory, options.rtol, options.atol) != CV_SUCCESS ||
      CVodeSetStopTime(cv.memory, request.tau_end) != CV_SUCCESS ||
      CVodeSetMinStep(cv.memory, kMinStepFraction * (request.tau_end - request.tau_begin)) !=
          CV_SUCCESS)
    return setup_failed("tolerances / stop time");
  cv.matrix = SUNDenseMatrix(d, d, context);
  if (!cv.matrix) return setup_failed("SUNDenseMatrix");
  cv.linear_solver = SUNLinSol_Dense(cv.y, cv.matrix, context);
  if (!cv.linear_solver) return setup_failed("SUNLinSol_Dense");
  if (CVodeSetLinearSolver(cv.memory, cv.linear_solver, cv.matrix) != CV_SUCCESS ||
      CVodeSetJacFn(cv.memory, jacobian_callback) != CV_SUCCESS)
    return setup_failed("dense linear solver");
  if (request.sensitivities) {
    const int Ns = d + np;
    cv.yS = N_VCloneVectorArray(Ns, cv.y);
    if (!cv.yS) return setup_failed("N_VCloneVectorArray");
    cv.num_sensitivities = Ns;
    for (int i = 0; i < Ns; ++i) {
      Eigen::Map<Eigen::VectorXd> s(N_VGetArrayPointer(cv.yS[i]), d);
      s.setZero();
      if (i < d) s(i) = 1.0;
    }
    std::vector<sunrealtype> atol_s(static_cast<size_t>(Ns), options.atol);
    if (CVodeSensInit(cv.memory, Ns, CV_STAGGERED, sensitivity_callback, cv.yS) != CV_SUCCESS ||
        CVodeSensSStolerances(cv.memory, options.rtol, atol_s.data()) != CV_SUCCESS ||
        CVodeSetSensErrCon(cv.memory, options.sensitivity_error_control ? SUNTRUE : SUNFALSE) != CV_SUCCESS)
      return setup_failed("forward sensitivities");
  }

  const int n_out = request.output_points >= 2 ? request.output_points : 0;
  if (n_out) {
    out.output_tau.resize(n_out);
    out.output_y.resize(d, n_out);
    out.output_tau(0) = request.tau_begin;
    out.output_y.col(0) = *request.y_begin;
  }
  const int calls = n_out ? n_out - 1 : 1;
  const double h = request.tau_end - request.tau_begin;
  long steps = 0;
  for (int c = 1; c <= calls; ++c) {
    const double tout = c == calls ? request.tau_end : request.tau_begin + h * c / calls;
    // max_steps bounds the whole segment, not each output interval.
    CVodeSetMaxNumSteps(cv.memory, std::max(1L, options.max_steps - steps));
    sunrealtype t = request.tau_begin;
    const int flag = CVode(cv.memory, tout, cv.y, &t, CV_NORMAL);
    long n = 0;
    CVodeGetNumSteps(cv.memory, &n);
    steps = n;
    out.steps = n;
    out.rhs_evaluations = data.rhs_evaluations;
    const Eigen::Map<const Eigen::VectorXd> y(N_VGetArrayPointer(cv.y), d);
    if (flag < 0) {
      const std::string cvodes = "CVODES " + flag_name(flag) +
                                 (data.cvodes_messages.empty() ? "" : ": " + data.cvodes_messages);
      if (data.last_failed) {
        out.tau_failure = data.failure_tau;
        return failed(data.failure_status, data.failure_why + " (" + cvodes + ")");
      }
      out.tau_failure = t;
      if (!data.check_state(t, y)) return failed(data.failure_status, data.failure_why);
      return failed(Status::kIntegratorFailure, cvodes);
    }
    sunrealtype t_internal = t;
    CVodeGetCurrentTime(cv.memory, &t_internal);
    if (t != tout || t_internal < tout) {  // defensive: success reported short of tout
      out.tau_failure = t_internal;
      if (data.last_failed) return failed(data.failure_status, data.failure_why);
      return failed(Status::kIntegratorFailure,
                    "CVODES returned at tau = " + format_double(t_internal) + " before reaching " +
                        format_double(tout) +
                        (data.cvodes_messages.empty() ? "" : " (" + data.cvodes_messages + ")"));
    }
    if (!data.check_state(t, y)) {
      out.tau_failure = t;
      return failed(data.failure_status, data.failure_why);
    }
    if (n_out) {
      out.output_tau(c) = tout;
      out.output_y.col(c) = y;
    }
    if (c == calls) out.y_end = y;
  }
  if (request.sensitivities) {
    sunrealtype t = 0.0;
    if (CVodeGetSens(cv.memory, &t, cv.yS) != CV_SUCCESS)
      return failed(Status::kIntegratorFailure, "CVodeGetSens failed: " + data.cvodes_messages);
    out.d_start.resize(d, d);
    out.d_parameters.resize(d, np);
    for (int i = 0; i < d + np; ++i) {
      const Eigen::Map<const Eigen::VectorXd> s(N_VGetArrayPointer(cv.yS[i]), d);
      if (i < d)
        out.d_start.col(i) = s;
      else
        out.d_parameters.col(i - d) = s;
    }
    if (!out.d_start.allFinite() || !out.d_parameters.allFinite()) {
      out.tau_failure = request.tau_end;
      return failed(Status::kNanDetected, "the sensitivities are NaN/Inf at the segment end");
    }
  }
  out.status = Status::kConverged;
  return out;
}

}  // namespace libopt::shooting
