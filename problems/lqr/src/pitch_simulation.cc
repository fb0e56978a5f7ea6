#include "libopt/problems/lqr/pitch_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace libopt::lqr {
namespace {

constexpr double kDeg = M_PI / 180.0;

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

double PitchScenario::theta_ref_rad(double t) const {
  if (t <= ramp_start_s) return 0;
  if (t >= ramp_end_s) return ramp_deg * kDeg;
  return ramp_deg * kDeg * (t - ramp_start_s) / (ramp_end_s - ramp_start_s);
}

double PitchScenario::gust_mps(double t) const {
  const double start = gust_centre_s - 0.5 * gust_length_s;
  if (gust_length_s <= 0 || t <= start || t >= start + gust_length_s) return 0;
  return 0.5 * gust_peak_mps * (1 - std::cos(2 * M_PI * (t - start) / gust_length_s));
}

double PitchScenario::pitch_programme_rad(double t) const {
  const double s = std::clamp((t - pitch_start_s) / (pitch_end_s - pitch_start_s), 0.0, 1.0);
  return (pitch_start_deg + s * (pitch_end_deg - pitch_start_deg)) * kDeg;
}

std::vector<double> PitchScenario::breakpoints() const {
  std::vector<double> b = {ramp_start_s, ramp_end_s, pitch_start_s, pitch_end_s};
  if (gust_length_s > 0) {
    b.push_back(gust_centre_s - 0.5 * gust_length_s);
    b.push_back(gust_centre_s + 0.5 * gust_length_s);
  }
  return b;
}

void PitchScenario::validate() const {
  for (double v : {ramp_start_s, ramp_end_s, ramp_deg, gust_peak_mps, gust_length_s, gust_centre_s,
                   pitch_start_deg, pitch_end_deg, pitch_start_s, pitch_end_s})
    require(std::isfinite(v), "pitch scenario: every value must be finite");
  require(ramp_end_s > ramp_start_s, "pitch scenario: ramp_end_s must be after ramp_start_s");
  require(gust_length_s >= 0, "pitch scenario: gust_length_s must be >= 0");
  require(pitch_end_s > pitch_start_s, "pitch scenario: pitch_end_s must be after pitch_start_s");
}

ScheduledPitchLoop::ScheduledPitchLoop(const VlmTable& table, std::vector<GainSchedulePoint> schedule,
                                       PitchScenario scenario, ActuatorModel actuator)
    : table_(table), schedule_(std::move(schedule)), scenario_(scenario), actuator_(actuator) {
  scenario_.validate();
  require(std::isfinite(actuator_.bandwidth_radps) && actuator_.bandwidth_radps > 0,
          "actuator bandwidth K_a must be > 0");
  require(std::isfinite(actuator_.limit_deg) && actuator_.limit_deg > 0,
          "actuator deflection limit must be > 0");
  require(std::any_of(schedule_.begin(), schedule_.end(),
                      [](const GainSchedulePoint& p) { return p.has_authority; }),
          "the gain schedule has no row with control authority");
}

PitchSignals ScheduledPitchLoop::signals(double t, const Eigen::VectorXd& x) const {
  const VlmRow c = table_.at(t);
  PitchSignals s;
  s.theta_ref = scenario_.theta_ref_rad(t);
  s.gust = scenario_.gust_mps(t);
  s.alpha = c.U > 0 ? (x(kW) - s.gust) / c.U : 0.0;
  s.gains = interpolate_gains(schedule_, t);
  s.commanded = s.gains.KP * (s.theta_ref - x(kTheta)) + s.gains.KI * x(kIntegral) -
                s.gains.KD * x(kQ);
  return s;
}

bool ScheduledPitchLoop::rhs(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) const {
  const VlmRow c = table_.at(t);
  if (!(c.U > 0)) return false;  // α = (w − w_d)/U is undefined at rest
  const PitchSignals s = signals(t, x);
  const double limit = actuator_.limit_deg * kDeg;
  const double delta = x(kDeflection);
  const double A_Omega = c.U;  // A_Ω = 2 m l_cx / M + U; the first term is not given (small)
  dxdt.resize(kPitchStateSize);
  dxdt(kW) = -c.A_V * s.alpha + A_Omega * x(kQ) - c.g * std::cos(scenario_.pitch_programme_rad(t)) * x(kTheta) +
             c.A_delta * delta;
  dxdt(kQ) = c.T_V * s.alpha - c.T_Omega * x(kQ) - c.T_delta * delta;
  dxdt(kTheta) = x(kQ);
  dxdt(kIntegral) = s.theta_ref - x(kTheta);
  dxdt(kDeflection) = actuator_.bandwidth_radps * (std::clamp(s.commanded, -limit, limit) - delta);
  return true;
}

PitchRhs ScheduledPitchLoop::as_rhs() const {
  return [this](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) { return rhs(t, x, dxdt); };
}

std::vector<double> ScheduledPitchLoop::breakpoints() const {
  std::vector<double> b = table_.times();
  const std::vector<double> s = scenario_.breakpoints();
  b.insert(b.end(), s.begin(), s.end());
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

PitchRhs reduced_step_rhs(const VlmRow& row, const PidGains& gains) {
  return [row, gains](double, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) {
    // x = [θ', θ, h], θ_ref = 1.
    const double delta = gains.KP * (1.0 - x(1)) + gains.KI * x(2) - gains.KD * x(0);
    dxdt(0) = row.T_V * x(1) - row.T_delta * delta;
    dxdt(1) = x(0);
    dxdt(2) = 1.0 - x(1);
    return true;
  };
}

}  // namespace libopt::lqr
