#pragma once
// Case 2: VLM pitch attitude — LQ design with integral action at max q, the
// closed-loop shape (ω_n, ζ, α), the gain schedule over the first-stage
// flight, and the scheduled controller with actuator and deflection limit
// on the time-varying pitch model (integrated with CVODES).

#include <string>
#include <vector>

#include "libopt/problems/lqr/pitch_design.h"
#include "libopt/problems/lqr/pitch_simulation.h"
#include "libopt/problems/lqr/vlm_table.h"
#include "libopt/solvers/ode_integrator.h"
#include "libopt/solvers/riccati.h"

namespace lqr_design {

// What the driver can serve: output points are kept in memory and written
// to vlm_flight.csv, step-response points every 1 ms.
constexpr double kMinOutputStepS = 1e-3;
constexpr double kMaxOutputPoints = 1e6;
constexpr double kMaxStepHorizonS = 100;

struct VlmSettings {
  std::string table_path;          // empty: the table shipped with libopt::lqr
  double design_time_s = 60;       // max dynamic pressure
  libopt::lqr::PitchWeights weights;
  libopt::lqr::ActuatorModel actuator;
  libopt::lqr::PitchScenario scenario;
  double step_horizon_s = 6;       // reduced-model step response at the design time
  double sim_start_s = 1;          // U(0) = 0: the angle of attack is undefined at lift-off
  double report_end_s = 80;        // peaks reported over [sim_start_s, report_end_s]
  double sim_end_s = 83;           // tail-off (report_end_s, sim_end_s] reported separately
  double output_step_s = 0.01;
  libopt::OdeOptions ode;
};

struct VlmResults {
  libopt::lqr::VlmRow design_row;
  libopt::CareResult care;
  libopt::lqr::PidGains design_gains;
  libopt::lqr::ClosedLoopShape shape;
  double overshoot_pct = 0;
  libopt::OdeResult step_response;               // [θ', θ, h] for a unit step
  std::vector<libopt::lqr::GainSchedulePoint> schedule;
  std::vector<double> no_authority_times_s;      // rows with T_δ = 0
  libopt::OdeResult flight;                      // [w, q, θ, h, δ_a]
  std::vector<libopt::lqr::PitchSignals> signals;  // at each flight output time
  double max_deflection_deg = 0, max_commanded_deflection_deg = 0, max_tracking_error_deg = 0;
  double tailoff_max_deflection_deg = 0, tailoff_max_commanded_deflection_deg = 0;
  bool limit_reached_before_tailoff = false;
  double deflection_limit_deg = 0;               // the actuator limit that was simulated
  libopt::Status status = libopt::Status::kConverged;
  std::string message;
};

// Throws std::invalid_argument naming what is wrong (loads the table to check
// the times against it).
void validate(const VlmSettings& settings);
// Runs the case; validates first.
VlmResults run_vlm(const VlmSettings& settings);

}  // namespace lqr_design
