#pragma once
// The VLS ascent as a multi-phase optimal-control problem, stated through
// libopt only (no costates, no derivatives):
//   x = (r, σ, u, v, m), control β (thrust elevation from the local
//   horizontal); one phase per stage burn (and a coast before the last
//   stage when asked); at each burnout the mass reaches its burnout value
//   and drops the stage structure; the last stage burns until the target
//   circular orbit (free final time), and no stage burns more than its
//   propellant (a lower bound on the mass of each burn: the direct path
//   enforces it, the indirect path's solutions are checked against it).
//   Objective: minimum time (L = 1) or maximum final mass (φ = −m(t_f)).
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/ocp.h"
#include "libopt/problems/vls/atmosphere.h"
#include "libopt/problems/vls/vehicle.h"

namespace libopt::vls {

// Below this squared relative speed (m²/s²) the angle of attack is
// undefined and the normal force q S C_N α — which vanishes with q ∝ V_r²
// together with its gradient — is taken as exactly zero.
inline constexpr double kStillAirSpeed2 = 1e-12;
// Regularisation of V_r in the Mach number, so that M is smooth at V_r = 0.
inline constexpr double kMachSpeedFloor = 1e-3;  // m/s

struct AscentPhase {
  Environment env;
  double thrust = 0.0, mass_flow = 0.0;
  int aero_set = 0;
  double aero_scale = 1.0;
  bool minimum_time = true;
  bool powered = true;
  double max_dynamic_pressure = 0.0;  // > 0: path constraint q ≤ q_max (direct path)
  // Free staging (AscentOptions::free_staging): the propellant is the
  // static parameter p(propellant_parameter), burnt in the fixed time
  // burn_time_s: k = p / t_Q, T = exhaust_velocity · k. −1: thrust and
  // mass_flow as given.
  int propellant_parameter = -1;
  double burn_time_s = 0.0, exhaust_velocity = 0.0;

  int num_states() const { return 5; }
  int num_controls() const { return powered ? 1 : 0; }
  int num_path_constraints() const { return max_dynamic_pressure > 0 && aero_set > 0 ? 1 : 0; }

  // Relative wind: speed² and the along/normal components in the local frame.
  template <class T>
  T relative_tangential(const Vec<T>& x) const {
    using std::cos;
    return x(3) - x(0) * (env.omega_e * std::cos(env.latitude_deg * M_PI / 180.0));
  }
  template <class T>
  T dynamic_pressure(const Vec<T>& x) const {
    const T w = relative_tangential(x);
    const T h_km = (x(0) - env.earth_radius_m) / 1000.0;
    return 0.5 * air_density<T>(h_km) * (x(2) * x(2) + w * w);
  }

  // p(0), when the problem declares it (make_problem does), scales the
  // aerodynamic forces: the homotopy parameter from vacuum (0) to the
  // configuration's aero_scale; without it, the member aero_scale does.
  template <class T>
  void dynamics(const T& /*t*/, const Vec<T>& x, const Vec<T>& u, const Vec<T>& p,
                Vec<T>& dx) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T& r = x(0);
    const T& ur = x(2);
    const T& v = x(3);
    const T& m = x(4);
    const T g = -env.mu / (r * r);
    dx(0) = ur;
    dx(1) = v / r;
    dx(2) = g + v * v / r;
    dx(3) = -ur * v / r;
    const T k = propellant_parameter >= 0 ? T(p(propellant_parameter)) / burn_time_s : T(mass_flow);
    dx(4) = -k;
    if (!powered) {
      dx(4) = 0.0 * r;
      return;
    }
    const T sb = sin(u(0)), cb = cos(u(0));
    T axial = propellant_parameter >= 0 ? T(exhaust_velocity * k) : T(thrust), normal = 0.0 * r;
    if (aero_set > 0 && (p.size() > 0 || aero_scale > 0.0)) {
      const T scale = p.size() > 0 ? T(p(0)) : T(aero_scale);
      const T w = relative_tangential(x);
      const T vr2 = ur * ur + w * w;
      const T h_km = (r - env.earth_radius_m) / 1000.0;
      const T q = 0.5 * air_density<T>(h_km) * vr2;
      const T mach = sqrt(vr2 + kMachSpeedFloor * kMachSpeedFloor) / speed_of_sound<T>(h_km);
      T CA, CN;
      aero_coefficients<T>(aero_set, env.aero_model, mach, CA, CN);
      const T qs = scale * env.reference_area_m2;
      axial = axial - qs * q * CA;
      if (value_of(vr2) > kStillAirSpeed2) {
        const T alpha = atan2(T(sb * w - ur * cb), T(cb * w + ur * sb));  // not expressions (autodiff.h)
        normal = qs * q * CN * alpha;
      }
    }
    dx(2) += (axial * sb + normal * cb) / m;
    dx(3) += (axial * cb - normal * sb) / m;
  }

  template <class T>
  T running_cost(const T& t, const Vec<T>&, const Vec<T>&, const Vec<T>&) const {
    T L = 0.0 * t;
    if (minimum_time) L += 1.0;
    return L;
  }

  template <class T>
  void path_constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& g) const {
    g(0) = dynamic_pressure(x) / max_dynamic_pressure - 1.0;
  }

  // Closed form of the minimum principle without aerodynamic forces
  // (thrust against (λ_u, λ_v), eq. 6.3): the start of the control solve.
  bool control_guess(double, const Eigen::VectorXd&, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd&, Eigen::VectorXd& u) const {
    if (!powered) return false;
    u.resize(1);
    u(0) = std::atan2(-lambda(2), -lambda(3));
    return true;
  }
};

struct LaunchState {
  Eigen::Matrix<double, 5, 1> x0;
  int num_constraints() const { return 5; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < 5; ++i) psi(i) = x(i) - x0(i);
  }
};

// Burnout of a stage: the mass has reached its burnout value, the stage
// structure is dropped; position and velocity are continuous.
struct Burnout {
  // x⁻, x⁺, time and parameters: 12 to 16 AD variables, above the default
  // fixed-size class of 8 (libopt/phase.h), which would leave the slower,
  // allocating, dynamically sized type.
  static constexpr int kMaxAdVariables = 16;
  double burnout_mass = 0.0, dropped_mass = 0.0;
  int num_constraints() const { return 6; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < 4; ++i) psi(i) = xp(i) - xm(i);
    psi(4) = xm(4) - burnout_mass;
    psi(5) = xp(4) - xm(4) + dropped_mass;
  }
};

// Burnout of stage `stage` when the propellant masses of the stages
// before the last are the free parameters p(1 + j) (AscentOptions::
// free_staging): the stage structure is ε_j p_j, so the mass before the
// drop is m_0 − Σ_{j<i} (1 + ε_j) p_j − p_i and the drop is ε_i p_i.
struct StagingBurnout {
  // x⁻, x⁺, time and parameters: 12 to 16 AD variables, above the default
  // fixed-size class of 8 (libopt/phase.h), which would leave the slower,
  // allocating, dynamically sized type.
  static constexpr int kMaxAdVariables = 16;
  double liftoff_mass = 0.0;
  std::vector<double> structure_ratio;  // ε_j of the stages before the last
  int stage = 0;
  int num_constraints() const { return 6; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>& p, Vec<T>& psi) const {
    for (int i = 0; i < 4; ++i) psi(i) = xp(i) - xm(i);
    T before = T(liftoff_mass) - p(1 + stage);
    for (int j = 0; j < stage; ++j) before -= (1.0 + structure_ratio[j]) * p(1 + j);
    psi(4) = xm(4) - before;
    psi(5) = xp(4) - xm(4) + structure_ratio[stage] * p(1 + stage);
  }
};

// End of a coast: ignition of the next stage, all states continuous.
struct Ignition {
  // x⁻, x⁺, time and parameters: 12 to 16 AD variables, above the default
  // fixed-size class of 8 (libopt/phase.h), which would leave the slower,
  // allocating, dynamically sized type.
  static constexpr int kMaxAdVariables = 16;
  int num_constraints() const { return 5; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < 5; ++i) psi(i) = xp(i) - xm(i);
  }
};

struct TargetOrbit {
  double radius = 0.0, mu = 0.0;
  bool maximise_mass = false;
  int num_constraints() const { return 3; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    psi(0) = x(0) - radius;
    psi(1) = x(2);
    psi(2) = x(3) - std::sqrt(mu / radius);
  }
  template <class T>
  T cost(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    T phi = 0.0 * t;
    if (maximise_mass) phi -= x(4);
    return phi;
  }
};

struct AscentOptions {
  double max_dynamic_pressure_pa = 0.0;  // > 0: q cap as a path constraint (direct path)
  double coast_guess_s = 800.0;          // initial guess of the coast length
  // Staging optimised with the trajectory: the propellant masses of every
  // stage but the last become free parameters p(1), p(2), … (kg, within
  // ±staging_bound_fraction of nominal, scale = nominal), each stage's
  // structure stays the nominal fraction ε_i = dropped / propellant of it,
  // its burn time is nominal (k_i = p_i / t_Q,i, T_i = c_i k_i with the
  // nominal exhaust speed c_i), and the last stage keeps its motor (thrust,
  // mass flow) with the propellant the lift-off mass leaves:
  // m_0 − reference_dry_mass − Σ (1 + ε_i) p_i.
  bool free_staging = false;
  double staging_bound_fraction = 0.4;
  // Direct path: r ≥ earth_radius + minimum_altitude_m in every phase after
  // the first (a state bound; the first phase starts on the pad). −∞: none.
  // Without it a minimum-violation solve of an unflyable vehicle may end
  // below the surface.
  double minimum_altitude_m = -std::numeric_limits<double>::infinity();
};

// Phase layout of a configuration.
struct PhaseLayout {
  std::vector<int> stage_of_phase;  // −1 for the coast
  int coast_phase = -1;
  int num_phases() const { return static_cast<int>(stage_of_phase.size()); }
};
PhaseLayout phase_layout(const Configuration& c);

// Free staging's design at propellant masses `p` of the stages before the
// last (kg, in order): every stage's propellant and structure (kg).
struct StagingDesign {
  std::vector<double> propellant_kg, structure_kg;
};
StagingDesign staging_design(const Configuration& c, const std::vector<double>& p);

// The multi-phase statement. Event times (burnouts, ignition, arrival) are
// free; their guesses come from the burn times.
OcpProblem make_problem(const Configuration& c, const AscentOptions& options = {});

}  // namespace libopt::vls
