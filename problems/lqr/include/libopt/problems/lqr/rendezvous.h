#pragma once
// Case 1 of the LQR gain design: ATV–ISS rendezvous on Hill–Clohessy–Wiltshire
// (HCW) relative dynamics (rendezvous thesis §3.2–3.4, eqs. 3.52 and 3.58).
// Frame: x along V-bar (flight direction), y along H-bar (out of plane),
// z along R-bar (radial); inputs are thrust forces in newtons.
// This header states models, weights and initial states only; solving the
// Riccati equation and simulating are the caller's (libopt::riccati,
// libopt::simulation).

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace libopt::lqr {

// Circular target orbit and chaser (Table 3 of the thesis).
struct OrbitParameters {
  double mu_m3ps2 = 3.986e14;        // Earth's gravitational parameter
  double altitude_m = 460e3;         // ISS altitude h
  double earth_radius_m = 6.37e6;    // R
  double chaser_mass_kg = 19600;     // ATV mass m

  // Orbital rate ω = √(μ/(R + h)³) (= 1.11850e-3 rad/s by default).
  double mean_motion_radps() const;
  // Throws std::invalid_argument naming a non-positive or non-finite field.
  void validate() const;
};

// x' = Ax + Bu with named states and inputs (CSV column names, with units).
struct LinearModel {
  Eigen::MatrixXd A, B;
  std::vector<std::string> state_names;  // e.g. "y_m", "vy_mps"
  std::vector<std::string> input_names;  // e.g. "uy_n"
};

enum class Subsystem { kHbar, kRvbar };          // out of plane (SISO), in plane (MIMO)
enum class Approach { kHbar, kVbar, kRbar };     // which initial state
enum class WeightFamily { kOriginal, kR, kQ };   // original design, R(n), Q(n)

std::string to_string(Subsystem s);     // "hbar", "rvbar"
std::string to_string(Approach a);      // "hbar", "vbar", "rbar"
std::string to_string(WeightFamily w);  // "original", "R", "Q"

// H-bar, eq. 3.52: x = [y, ẏ], A = [[0, 1], [−ω², 0]], B = [0, 1/m]ᵀ.
LinearModel hbar_model(const OrbitParameters& orbit);
// RV-bar, eq. 3.58: x = [x, z, ẋ, ż],
// A = [[0,0,1,0],[0,0,0,1],[0,0,0,2ω],[0,3ω²,−2ω,0]], B = [0; 0; I/m].
LinearModel rvbar_model(const OrbitParameters& orbit);
LinearModel model(Subsystem subsystem, const OrbitParameters& orbit);

// The "original" weights (eqs. 3.67–3.70) and how the variants scale them:
// R(n) multiplies R by r_factor·n; Q(n) multiplies the position weights by
// q_factor·n (velocity weights unchanged).
struct WeightDesign {
  Eigen::VectorXd hbar_q = Eigen::Vector2d(2000, 1);
  Eigen::VectorXd hbar_r = Eigen::VectorXd::Constant(1, 1.0);
  Eigen::VectorXd rvbar_q = Eigen::Vector4d(2000, 1000, 1, 1);
  Eigen::VectorXd rvbar_r = Eigen::Vector2d(1, 1);
  double r_factor = 20;  // the thesis' n_R = 20:20:100
  double q_factor = 2;   // the thesis' n_Q = 2:2:10

  // Throws std::invalid_argument naming a wrong size or a negative weight.
  void validate() const;
};

struct Weights {
  Eigen::MatrixXd Q, R;
};

// Weights of one variant; n is ignored for kOriginal and must be ≥ 1 otherwise.
Weights variant_weights(Subsystem subsystem, WeightFamily family, int n, const WeightDesign& design);

// The thesis' initial states (§4.1–4.2), in the state order of each model.
struct InitialStates {
  Eigen::VectorXd hbar = Eigen::Vector2d(5.175, 3.1);
  Eigen::VectorXd vbar = Eigen::Vector4d(11.175, 0.305, 1.27, -2.05);
  Eigen::VectorXd rbar = Eigen::Vector4d(0.175, 15.305, 3.27, -3.05);

  const Eigen::VectorXd& of(Approach approach) const;
  void validate() const;  // sizes 2, 4, 4 and finite
};

Subsystem subsystem_of(Approach approach);  // H-bar approach → kHbar, else kRvbar

struct Variant {
  Approach approach;
  WeightFamily family;
  int n;  // 0 for the original design
  Subsystem subsystem() const { return subsystem_of(approach); }
};

// The designs of Tables 4–7: for each approach (H-bar, V-bar, R-bar) the
// original weights, then R(1..n_max), then Q(1..n_max).
std::vector<Variant> table_variants(int n_max = 5);

}  // namespace libopt::lqr
