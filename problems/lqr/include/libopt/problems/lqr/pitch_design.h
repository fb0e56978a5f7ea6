#pragma once
// Case 2 of the LQR gain design: VLM pitch attitude with integral action
// (VLM thesis §3.1–3.2, §4.2–4.3).
//
// Reduced rigid-body model θ'' = T_V θ − T_δ δ with h_θ' = θ_ref − θ. For the
// regulator (θ_ref = 0) the state is z = [θ', θ, h_θ]:
//     A = [[0, T_V, 0], [1, 0, 0], [0, −1, 0]],  B = [−T_δ, 0, 0]ᵀ,
// and u = −Kz is the PID law δ = K_P(θ_ref − θ) + K_I h_θ − K_D θ' with
//     K_D = K₁,  K_P = K₂,  K_I = −K₃.
//
// Closed loop of the reduced model under that law (b = −T_δ > 0):
//     θ''' + bK_D θ'' + (bK_P − T_V) θ' + bK_I θ = b(K_P θ_ref' + K_I θ_ref),
// characteristic polynomial s³ + bK_D s² + (bK_P − T_V) s + bK_I. Matching it
// with (s² + 2ζω_n s + ω_n²)(s + αω_n) = s³ + (2ζ+α)ω_n s² + (1+2ζα)ω_n² s + αω_n³
// (eq. 3.2.6) gives the schedule
//     K_D = (2ζ+α)ω_n / b,  K_P = ((1+2ζα)ω_n² + T_V) / b,  K_I = αω_n³ / b.
// The thesis' eq. 3.2.7 prints T_V/U in K_P; with T_V per radian of angle of
// attack, as in the table, the term is T_V itself.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "libopt/problems/lqr/vlm_table.h"

namespace libopt::lqr {

struct PidGains {
  double KP = 0, KI = 0, KD = 0;
};

// The closed-loop shape kept constant by the gain schedule (eq. 3.2.6).
struct ClosedLoopShape {
  double wn = 0;     // ω_n, rad/s
  double zeta = 0;   // ζ
  double alpha = 0;  // α: the real pole sits at −αω_n
};

// LQ design data at the design instant (thesis: t ≈ 60 s, max q).
struct PitchWeights {
  Eigen::Vector3d q_diag = Eigen::Vector3d(0.05, 1.5, 0.75);  // on [θ', θ, h_θ]
  double r = 0.01;
};

// Regulator matrices of the reduced model at one table row.
Eigen::Matrix3d reduced_pitch_A(const VlmRow& row);
Eigen::Vector3d reduced_pitch_B(const VlmRow& row);

// K (1×3 LQR gain on [θ', θ, h_θ]) → PID gains, and back.
PidGains pid_from_state_feedback(const Eigen::RowVector3d& K);
Eigen::RowVector3d state_feedback_from_pid(const PidGains& gains);

// Monic characteristic polynomial [c2, c1, c0] of the reduced closed loop.
Eigen::Vector3d closed_loop_polynomial(const VlmRow& row, const PidGains& gains);
Eigen::Vector3d shape_polynomial(const ClosedLoopShape& shape);

// (ω_n, ζ, α) from the three closed-loop poles: a complex pair forms the
// quadratic and the real pole is −αω_n; with three real poles the slowest
// is −αω_n and the two fast ones form the quadratic (ζ > 1).
// Throws std::invalid_argument unless there are three poles in the open left half-plane.
ClosedLoopShape shape_from_poles(const Eigen::VectorXcd& poles);

// Gains that give the reduced model at `row` the characteristic polynomial of
// `shape`; std::nullopt when T_δ = 0 (no control authority at that instant).
std::optional<PidGains> scheduled_gains(const VlmRow& row, const ClosedLoopShape& shape);

struct GainSchedulePoint {
  double t_s = 0;
  bool has_authority = false;  // false: T_δ = 0, gains undefined (reported, not divided by)
  PidGains gains;
};
std::vector<GainSchedulePoint> gain_schedule(const VlmTable& table, const ClosedLoopShape& shape);

// Piecewise-linear interpolation of the schedule's gains in time; before the
// first and after the last row with authority the nearest gains are held
// (the flight computer cannot divide by T_δ = 0). Throws std::invalid_argument
// if no row has authority.
PidGains interpolate_gains(const std::vector<GainSchedulePoint>& schedule, double t);

}  // namespace libopt::lqr
