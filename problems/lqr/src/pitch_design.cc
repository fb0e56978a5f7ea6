#include "libopt/problems/lqr/pitch_design.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace libopt::lqr {

Eigen::Matrix3d reduced_pitch_A(const VlmRow& row) {
  Eigen::Matrix3d A;
  A << 0, row.T_V, 0,
       1, 0, 0,
       0, -1, 0;
  return A;
}

Eigen::Vector3d reduced_pitch_B(const VlmRow& row) { return {-row.T_delta, 0, 0}; }

PidGains pid_from_state_feedback(const Eigen::RowVector3d& K) {
  // u = −K[θ', θ, h] = −K₁θ' − K₂θ − K₃h  vs  δ = −K_D θ' − K_P θ + K_I h (θ_ref = 0).
  return {K(1), -K(2), K(0)};
}

Eigen::RowVector3d state_feedback_from_pid(const PidGains& g) { return {g.KD, g.KP, -g.KI}; }

Eigen::Vector3d closed_loop_polynomial(const VlmRow& row, const PidGains& g) {
  const double b = -row.T_delta;
  return {b * g.KD, b * g.KP - row.T_V, b * g.KI};
}

Eigen::Vector3d shape_polynomial(const ClosedLoopShape& s) {
  return {(2 * s.zeta + s.alpha) * s.wn, (1 + 2 * s.zeta * s.alpha) * s.wn * s.wn,
          s.alpha * s.wn * s.wn * s.wn};
}

ClosedLoopShape shape_from_poles(const Eigen::VectorXcd& poles) {
  if (poles.size() != 3)
    throw std::invalid_argument("shape_from_poles: expected 3 poles, got " +
                                std::to_string(poles.size()));
  for (Eigen::Index i = 0; i < 3; ++i)
    if (!(poles(i).real() < 0))
      throw std::invalid_argument("shape_from_poles: every pole must have Re < 0");
  // The real pole (the one with the smallest |imag|) — with three real poles
  // the slowest one — is −αω_n; the other two are the quadratic's roots.
  std::vector<std::complex<double>> p(poles.data(), poles.data() + 3);
  const bool all_real = std::all_of(p.begin(), p.end(), [](const std::complex<double>& z) {
    return std::abs(z.imag()) <= 1e-12 * std::abs(z);
  });
  auto slow_real = std::min_element(p.begin(), p.end(), [all_real](const auto& a, const auto& b) {
    return all_real ? std::abs(a.real()) < std::abs(b.real()) : std::abs(a.imag()) < std::abs(b.imag());
  });
  const double real_pole = slow_real->real();
  p.erase(slow_real);
  // (s − p₁)(s − p₂) = s² − (p₁ + p₂)s + p₁p₂ = s² + 2ζω_n s + ω_n².
  const double sum = (p[0] + p[1]).real();
  const double product = (p[0] * p[1]).real();
  ClosedLoopShape shape;
  shape.wn = std::sqrt(product);
  shape.zeta = -sum / (2 * shape.wn);
  shape.alpha = -real_pole / shape.wn;
  return shape;
}

std::optional<PidGains> scheduled_gains(const VlmRow& row, const ClosedLoopShape& shape) {
  const double b = -row.T_delta;
  if (!(b > 0)) return std::nullopt;  // no control authority: nothing to divide by
  const Eigen::Vector3d c = shape_polynomial(shape);
  return PidGains{(c(1) + row.T_V) / b, c(2) / b, c(0) / b};
}

std::vector<GainSchedulePoint> gain_schedule(const VlmTable& table, const ClosedLoopShape& shape) {
  std::vector<GainSchedulePoint> schedule;
  for (const VlmRow& row : table.rows()) {
    GainSchedulePoint point;
    point.t_s = row.t_s;
    if (const auto gains = scheduled_gains(row, shape)) {
      point.has_authority = true;
      point.gains = *gains;
    }
    schedule.push_back(point);
  }
  return schedule;
}

PidGains interpolate_gains(const std::vector<GainSchedulePoint>& schedule, double t) {
  std::vector<const GainSchedulePoint*> valid;
  for (const auto& p : schedule)
    if (p.has_authority) valid.push_back(&p);
  if (valid.empty()) throw std::invalid_argument("interpolate_gains: no row has control authority");
  if (t <= valid.front()->t_s) return valid.front()->gains;
  if (t >= valid.back()->t_s) return valid.back()->gains;
  std::size_t i = 1;
  while (valid[i]->t_s < t) ++i;
  const GainSchedulePoint& a = *valid[i - 1];
  const GainSchedulePoint& b = *valid[i];
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  auto mix = [s](double x, double y) { return x + s * (y - x); };
  return {mix(a.gains.KP, b.gains.KP), mix(a.gains.KI, b.gains.KI), mix(a.gains.KD, b.gains.KD)};
}

}  // namespace libopt::lqr
