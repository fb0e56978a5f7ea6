#pragma once
// Validation models of the VLM pitch controller (VLM thesis §2.6, §2.8, §4.4),
// written as right-hand sides x' = f(t, x) for any ODE integrator.
//
// The thesis' pitch reference came from ASTOS and is not in the documents, so
// validation is on deviations from the reference trajectory: the linear
// time-varying pitch model of eq. 2.6.4 with the table's coefficients,
//     w' = −A_V α + A_Ω q − g cos θ̄(t) θ + A_δ δ_a,     α = (w − w_d)/U, A_Ω ≈ U
//     q' =  T_V α − T_Ω q − T_δ δ_a
//     θ' =  q
//     h' =  θ_ref − θ                                    (integral of the error)
//     δ_a' = K_a (sat(δ_c) − δ_a)                        (actuator K_a/(s + K_a))
//     δ_c = K_P(t)(θ_ref − θ) + K_I(t) h − K_D(t) q      (scheduled PID)
// State order: [w, q, θ, h, δ_a] in m/s, rad/s, rad, rad·s, rad.

#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "libopt/problems/lqr/pitch_design.h"
#include "libopt/problems/lqr/vlm_table.h"

namespace libopt::lqr {

// Same signature as libopt::OdeRhs (this layer never includes a solver).
using PitchRhs = std::function<bool(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt)>;

// Default scenario of docs/lqr-gain-design.md: θ_ref ramps by 1° between 10 and 20 s, and a
// (1 − cos) wind gust of 10 m/s peak and 2 s length is centred on max q.
struct PitchScenario {
  double ramp_start_s = 10, ramp_end_s = 20, ramp_deg = 1;
  double gust_peak_mps = 10, gust_length_s = 2, gust_centre_s = 60;
  // Reference pitch programme θ̄(t), linear between these (an assumption: the
  // ASTOS programme is not in the documents).
  double pitch_start_deg = 90, pitch_end_deg = 40, pitch_start_s = 0, pitch_end_s = 83;

  double theta_ref_rad(double t) const;
  double gust_mps(double t) const;
  double pitch_programme_rad(double t) const;
  // Times where the scenario's inputs have kinks (for the integrator).
  std::vector<double> breakpoints() const;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct ActuatorModel {
  double bandwidth_radps = 28;    // K_a
  double limit_deg = 3;           // nozzle deflection limit
};

enum PitchState : int { kW = 0, kQ = 1, kTheta = 2, kIntegral = 3, kDeflection = 4 };
constexpr int kPitchStateSize = 5;

// Everything the closed loop needs at one instant (for outputs and plots).
struct PitchSignals {
  double theta_ref = 0, gust = 0, alpha = 0;
  double commanded = 0;  // δ_c before the limit, rad
  PidGains gains;
};

class ScheduledPitchLoop {
 public:
  ScheduledPitchLoop(const VlmTable& table, std::vector<GainSchedulePoint> schedule,
                     PitchScenario scenario, ActuatorModel actuator);

  // The right-hand side; valid for t within the table with U(t) > 0.
  // Returns false where U = 0 (the angle of attack is undefined).
  bool rhs(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) const;
  PitchRhs as_rhs() const;
  PitchSignals signals(double t, const Eigen::VectorXd& x) const;
  // Table rows and scenario kinks: where f is not smooth.
  std::vector<double> breakpoints() const;

 private:
  VlmTable table_;  // a copy: the loop outlives any caller's table
  std::vector<GainSchedulePoint> schedule_;
  PitchScenario scenario_;
  ActuatorModel actuator_;
};

// Reduced model at one row under fixed PID gains, unit step in θ_ref:
// state [θ', θ, h_θ] (for the max-q step response and its overshoot).
PitchRhs reduced_step_rhs(const VlmRow& row, const PidGains& gains);

}  // namespace libopt::lqr
