#include "vlm_case.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lqr_design {

using namespace libopt::lqr;

namespace {

constexpr double kDeg = 180.0 / M_PI;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("vlm: " + message);
}

// Output times from start to end every `step`. A time a rounding error
// from a breakpoint (sorted) is put on it: the integrator stops exactly at
// a breakpoint and cannot restart towards a time 1e-15 s away (CVODES
// CV_TOO_CLOSE).
std::vector<double> grid(double start, double end, double step,
                         const std::vector<double>& breakpoints = {}) {
  std::vector<double> t;
  const long n = std::lround(std::ceil((end - start) / step - 1e-9));
  for (long i = 0; i <= n; ++i) {
    double ti = std::min(end, start + step * i);
    const auto b = std::lower_bound(breakpoints.begin(), breakpoints.end(), ti);
    for (auto it : {b, b == breakpoints.begin() ? b : b - 1}) {
      if (it != breakpoints.end() && std::abs(*it - ti) <= 1e-9 * std::max(1.0, std::abs(ti))) ti = *it;
    }
    if (t.empty() || ti > t.back()) t.push_back(ti);
  }
  return t;
}

VlmTable load_table(const VlmSettings& s) {
  return s.table_path.empty() ? VlmTable::builtin() : VlmTable::load(s.table_path);
}

}  // namespace

void validate(const VlmSettings& s) {
  const VlmTable table = load_table(s);
  require(s.design_time_s >= table.start_time() && s.design_time_s <= table.end_time(),
          "design_time_s must lie inside the coefficient table");
  require(s.sim_start_s >= table.start_time() && s.sim_start_s < s.report_end_s &&
              s.report_end_s <= s.sim_end_s && s.sim_end_s <= table.end_time(),
          "need table start <= sim_start_s < report_end_s <= sim_end_s <= table end");
  require(table.at(s.sim_start_s).U > 0, "sim_start_s must be after lift-off (U > 0)");
  require(s.output_step_s >= kMinOutputStepS && s.step_horizon_s > 0 && s.step_horizon_s <= kMaxStepHorizonS,
          "need output_step_s >= " + std::to_string(kMinOutputStepS) + " and 0 < step_horizon_s <= " +
              std::to_string(kMaxStepHorizonS));
  require((s.sim_end_s - s.sim_start_s) / s.output_step_s <= kMaxOutputPoints,
          "(sim_end_s - sim_start_s) / output_step_s gives more than " +
              std::to_string(static_cast<long>(kMaxOutputPoints)) + " output points: raise output_step_s");
  s.scenario.validate();
  require(s.weights.q_diag.allFinite() && s.weights.q_diag.minCoeff() >= 0 && s.weights.r > 0,
          "q_diag must be >= 0 and r > 0");
  require(s.actuator.bandwidth_radps > 0 && s.actuator.limit_deg > 0,
          "actuator bandwidth and deflection limit must be > 0");
  std::string why;
  require(s.ode.validate(&why), why);
}

VlmResults run_vlm(const VlmSettings& s) {
  validate(s);
  const VlmTable table = load_table(s);
  VlmResults r;
  r.design_row = table.at(s.design_time_s);
  const Eigen::Matrix3d A = reduced_pitch_A(r.design_row);
  const Eigen::Vector3d B = reduced_pitch_B(r.design_row);
  r.care = libopt::solve_care(A, B, Eigen::Matrix3d(s.weights.q_diag.asDiagonal()),
                              Eigen::MatrixXd::Constant(1, 1, s.weights.r));
  if (!r.care.usable()) {
    // T_δ = 0 at the design instant leaves (A, B) unstabilisable: no design exists.
    r.status = r.care.status == libopt::Status::kInvalidInput ? libopt::Status::kUnreachable
                                                              : r.care.status;
    r.message = "LQ design at t = " + std::to_string(s.design_time_s) + " s: " + r.care.message;
    return r;
  }
  r.design_gains = pid_from_state_feedback(r.care.K.row(0));
  r.shape = shape_from_poles(r.care.closed_loop_eigenvalues);

  // Max-q step response of the reduced model under the design gains.
  r.step_response = libopt::integrate(reduced_step_rhs(r.design_row, r.design_gains), 0.0,
                                      Eigen::Vector3d::Zero(), grid(0, s.step_horizon_s, 1e-3), s.ode);
  if (!libopt::succeeded(r.step_response.status)) {
    r.status = r.step_response.status;
    r.message = "step response: " + r.step_response.message;
    return r;
  }
  double peak = 0;
  for (const auto& x : r.step_response.states) peak = std::max(peak, x(1));
  r.overshoot_pct = 100.0 * (peak - 1.0);

  r.schedule = gain_schedule(table, r.shape);
  for (const auto& p : r.schedule)
    if (!p.has_authority) r.no_authority_times_s.push_back(p.t_s);

  r.deflection_limit_deg = s.actuator.limit_deg;
  const ScheduledPitchLoop loop(table, r.schedule, s.scenario, s.actuator);
  libopt::OdeOptions ode = s.ode;
  ode.discontinuities = loop.breakpoints();
  r.flight = libopt::integrate(loop.as_rhs(), s.sim_start_s, Eigen::VectorXd::Zero(kPitchStateSize),
                               grid(s.sim_start_s, s.sim_end_s, s.output_step_s, ode.discontinuities), ode);
  for (std::size_t i = 0; i < r.flight.times.size(); ++i) {
    const double t = r.flight.times[i];
    const Eigen::VectorXd& x = r.flight.states[i];
    const PitchSignals sig = loop.signals(t, x);
    r.signals.push_back(sig);
    const double deflection = std::abs(x(kDeflection)) * kDeg;
    const double commanded = std::abs(sig.commanded) * kDeg;
    if (t <= s.report_end_s) {
      r.max_deflection_deg = std::max(r.max_deflection_deg, deflection);
      r.max_commanded_deflection_deg = std::max(r.max_commanded_deflection_deg, commanded);
      r.max_tracking_error_deg =
          std::max(r.max_tracking_error_deg, std::abs(sig.theta_ref - x(kTheta)) * kDeg);
    } else {
      r.tailoff_max_deflection_deg = std::max(r.tailoff_max_deflection_deg, deflection);
      r.tailoff_max_commanded_deflection_deg =
          std::max(r.tailoff_max_commanded_deflection_deg, commanded);
    }
  }
  r.limit_reached_before_tailoff = r.max_commanded_deflection_deg >= s.actuator.limit_deg;
  if (!libopt::succeeded(r.flight.status)) {
    r.status = r.flight.status;
    r.message = "scheduled flight simulation: " + r.flight.message;
  }
  return r;
}

}  // namespace lqr_design
