#pragma once
// The VLS ascent in three dimensions, to a circular orbit of any
// inclination the launch site can reach. Same vehicle, stages, phase
// layout, atmosphere, aerodynamics, objectives and options as the planar
// model (ascent.h); only the kinematics change.
//
// Frame: Earth-centred inertial, z on the spin axis, x through the pad's
// meridian at lift-off; spherical Earth (Environment::mu, earth_radius_m),
// no J2. State x = (r_x, r_y, r_z, v_x, v_y, v_z, m): 7 states.
//
// Earth rotation: the air moves with the Earth, v_air = ω × r with
// ω = omega_e ẑ. The velocity relative to the air, w = v − ω × r, sets the
// Mach number, the dynamic pressure and the angle of attack α = ∠(e, w)
// between the thrust axis e and w. The axial force q S C_A acts along −e,
// the normal force q S C_N α along the body normal, i.e. perpendicular to
// e, in the plane of e and w, against w's component normal to e (that is
// the planar model's convention, so the two agree in the plane; for small
// α it is the direction of e's component normal to w). As in the planar
// model, the Mach number uses √(|w|² + kMachSpeedFloor²) and the normal
// force is zero below |w|² = kStillAirSpeed2 (lift-off).
//
// Control: thrust pitch θ (elevation above the local horizontal, as the
// planar β) and heading ψ (azimuth from local north towards east), both
// angles, flagged in PhaseOptions::angle_controls:
//   e = sin θ û + cos θ (sin ψ ê + cos ψ n̂),  û = r/|r|, ê ∝ ẑ × r, n̂ = û × ê.
// Two angles rather than a unit 3-vector: every (θ, ψ) is a unit thrust
// axis, so there is no norm constraint; the indirect path's control solve
// stays an unconstrained Newton search over two periodic variables (it
// would otherwise need a multiplier for |e| = 1), and the direct path
// needs no equality path constraint, which OcpProblem does not state
// (g ≤ 0 only). The price: at vertical thrust (θ = ±90°) ψ has no effect,
// so H_ψψ = 0 there and the control solve's Hessian is singular in ψ —
// vertical flight is only the lift-off instant, where the closed-form
// start (thrust against λ_v) gives the direction directly. The east/north
// frame is undefined on the spin axis (|r_z| = |r|): an ascent from
// Alcântara (2.3° S) covers far less than the 87.7° of arc to a pole.
//
// Launch: from the pad at geocentric latitude Environment::latitude_deg
// (Alcântara, 2.3° S), on the surface (Mission::initial_radius_m), moving
// with the Earth (ω × r) or, when asked (PadVelocity::kMissionTangential),
// eastwards at Mission::initial_tangential_mps — the planar model's
// lift-off speed (463.8318 m/s in the shipped configurations, 0.9 m/s
// short of ω × r, as in the thesis).
//
// Target: circular orbit of radius R_t and inclination i, right ascension
// and position in the orbit free:
//   (|r|² − R_t²)/(2 R_t) = 0,  r·v/R_t = 0,  (|v|² − v_c²)/(2 v_c) = 0,
//   ((r × v)_z − |r × v| cos i)/R_t = 0,      v_c = √(μ/R_t).
// The squared forms vanish with the plain ones and have the same gradient
// there, without square roots. (r × v)_z = |h| cos i fixes the sense of
// rotation too: i < 90° prograde, i > 90° retrograde. Reachable without a
// plane change: |δ| ≤ i ≤ 180° − |δ|.
#include <cmath>

#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/ocp.h"
#include "libopt/problems/vls/ascent.h"
#include "libopt/problems/vls/atmosphere.h"
#include "libopt/problems/vls/vehicle.h"
#include "libopt/trajectory.h"

namespace libopt::vls {

inline constexpr int kStates3d = 7;

// Below this ratio |e × w|²/(e·w)² (α ≲ 0.6°) the factor α/sin α·(1/|w|)
// of the normal force is evaluated by its series in |e × w|², so that it
// stays smooth (and its AD derivatives exact) as the wind aligns with the
// thrust axis.
inline constexpr double kSmallAngleRatio = 1e-4;

enum class PadVelocity {
  kEarthRotation,      // ω × r: at rest on the rotating Earth (default)
  kMissionTangential,  // eastwards at Mission::initial_tangential_mps (the planar lift-off)
};

// The planar model's options (q cap, coast guess) and the pad velocity.
struct Ascent3dOptions : AscentOptions {
  Ascent3dOptions() = default;
  Ascent3dOptions(const AscentOptions& planar) : AscentOptions(planar) {}  // NOLINT: implicit
  PadVelocity pad_velocity = PadVelocity::kEarthRotation;
};

namespace internal {

// Local vertical/east/north unit vectors at position r (ê ∝ ẑ × r).
template <class T>
void local_frame(const T& rx, const T& ry, const T& rz, T up[3], T east[3], T north[3]) {
  using std::sqrt;
  const T rho2 = rx * rx + ry * ry;
  const T rho = sqrt(rho2);
  const T r = sqrt(rho2 + rz * rz);
  up[0] = rx / r;
  up[1] = ry / r;
  up[2] = rz / r;
  east[0] = -ry / rho;
  east[1] = rx / rho;
  east[2] = 0.0 * rx;
  north[0] = -rz * rx / (r * rho);
  north[1] = -rz * ry / (r * rho);
  north[2] = rho / r;
}

}  // namespace internal

struct AscentPhase3d {
  // 7 states + 2 controls + time (+ parameters): a 16-slot AD class is
  // compiled for it (libopt/phase.h).
  static constexpr int kMaxAdVariables = 16;
  Environment env;
  double thrust = 0.0, mass_flow = 0.0;
  int aero_set = 0;
  double aero_scale = 1.0;
  bool minimum_time = true;
  bool powered = true;
  double max_dynamic_pressure = 0.0;  // > 0: path constraint q ≤ q_max (direct path)

  int num_states() const { return kStates3d; }
  int num_controls() const { return powered ? 2 : 0; }
  int num_path_constraints() const { return max_dynamic_pressure > 0 && aero_set > 0 ? 1 : 0; }

  // Velocity relative to the air, w = v − ω × r.
  template <class T>
  void relative_velocity(const Vec<T>& x, T w[3]) const {
    w[0] = x(3) + env.omega_e * x(1);
    w[1] = x(4) - env.omega_e * x(0);
    w[2] = x(5) + 0.0 * x(0);
  }
  template <class T>
  T radius(const Vec<T>& x) const {
    using std::sqrt;
    return sqrt(x(0) * x(0) + x(1) * x(1) + x(2) * x(2));
  }
  template <class T>
  T dynamic_pressure(const Vec<T>& x) const {
    T w[3];
    relative_velocity(x, w);
    const T h_km = (radius(x) - env.earth_radius_m) / 1000.0;
    return 0.5 * air_density<T>(h_km) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }
  // Unit thrust axis for pitch u(0), heading u(1) at position x(0..2).
  template <class T>
  void thrust_axis(const Vec<T>& x, const Vec<T>& u, T e[3]) const {
    using std::cos;
    using std::sin;
    T up[3], east[3], north[3];
    internal::local_frame(x(0), x(1), x(2), up, east, north);
    const T sp = sin(u(0)), cp = cos(u(0)), sh = sin(u(1)), ch = cos(u(1));
    for (int i = 0; i < 3; ++i) e[i] = sp * up[i] + cp * (sh * east[i] + ch * north[i]);
  }

  template <class T>
  void dynamics(const T& /*t*/, const Vec<T>& x, const Vec<T>& u, const Vec<T>& /*p*/,
                Vec<T>& dx) const {
    using std::atan2;
    using std::sqrt;
    const T r = radius(x);
    const T gk = -env.mu / (r * r * r);
    for (int i = 0; i < 3; ++i) {
      dx(i) = x(3 + i);
      dx(3 + i) = gk * x(i);
    }
    if (!powered) {
      dx(6) = 0.0 * r;
      return;
    }
    dx(6) = T(-mass_flow);
    T e[3];
    thrust_axis(x, u, e);
    T axial = T(thrust);
    T normal[3] = {0.0 * r, 0.0 * r, 0.0 * r};
    if (aero_set > 0 && aero_scale > 0.0) {
      T w[3];
      relative_velocity(x, w);
      const T vr2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const T h_km = (r - env.earth_radius_m) / 1000.0;
      const T q = 0.5 * air_density<T>(h_km) * vr2;
      const T mach = sqrt(vr2 + kMachSpeedFloor * kMachSpeedFloor) / speed_of_sound<T>(h_km);
      T CA, CN;
      aero_coefficients<T>(aero_set, env.aero_model, mach, CA, CN);
      const double qs = aero_scale * env.reference_area_m2;
      axial = axial - qs * q * CA;
      if (value_of(vr2) > kStillAirSpeed2) {
        // a = e·w = |w| cos α, c = e × w with |c| = |w| sin α; w's part
        // normal to e is c × e (no cancellation, unlike w − a e). The force
        // −q S C_N α (c × e)/|c| = −q S C_N k (c × e) with k = α/|c|.
        const T a = e[0] * w[0] + e[1] * w[1] + e[2] * w[2];
        const T c[3] = {e[1] * w[2] - e[2] * w[1], e[2] * w[0] - e[0] * w[2],
                        e[0] * w[1] - e[1] * w[0]};
        const T s2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        const double a_val = value_of(a), s2_val = value_of(s2);
        bool has_normal = true;
        T k;
        if (a_val > 0.0 && s2_val < kSmallAngleRatio * a_val * a_val) {
          // atan(s/a)/s = (1/a)(1 − z/3 + z²/5 − z³/7 + …), z = s²/a² < 1e-4:
          // the next term is below 1e-17 of the sum.
          const T z = s2 / (a * a);
          k = (1.0 - z * (1.0 / 3.0 - z * (1.0 / 5.0 - z / 7.0))) / a;
        } else if (s2_val <= 1e-24 * value_of(vr2)) {
          // Wind exactly from behind (α = π): no normal direction; by
          // symmetry no normal force. Never met on an ascent.
          has_normal = false;
        } else {
          const T s = sqrt(s2);
          const T alpha = atan2(s, a);
          k = alpha / s;
        }
        if (has_normal) {
          const T f = -(qs * q * CN * k);
          normal[0] = f * (c[1] * e[2] - c[2] * e[1]);
          normal[1] = f * (c[2] * e[0] - c[0] * e[2]);
          normal[2] = f * (c[0] * e[1] - c[1] * e[0]);
        }
      }
    }
    for (int i = 0; i < 3; ++i) dx(3 + i) += (axial * e[i] + normal[i]) / x(6);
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

  // Without aerodynamic forces the minimum principle points the thrust
  // against λ_v (the primer vector): the start of the control solve.
  bool control_guess(double, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                     const Eigen::VectorXd&, Eigen::VectorXd& u) const;
};

struct LaunchState3d {
  Eigen::Matrix<double, kStates3d, 1> x0;
  int num_constraints() const { return kStates3d; }
  template <class T>
  void constraints(const T&, const Vec<T>&, const Vec<T>& x, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < kStates3d; ++i) psi(i) = x(i) - x0(i);
  }
};

// Burnout: the mass has reached its burnout value, the stage structure is
// dropped; position and velocity are continuous.
struct Burnout3d {
  static constexpr int kMaxAdVariables = 16;  // x⁻, x⁺ and time: 15 AD variables
  double burnout_mass = 0.0, dropped_mass = 0.0;
  int num_constraints() const { return 8; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < 6; ++i) psi(i) = xp(i) - xm(i);
    psi(6) = xm(6) - burnout_mass;
    psi(7) = xp(6) - xm(6) + dropped_mass;
  }
};

// End of a coast: ignition of the next stage, all states continuous.
struct Ignition3d {
  static constexpr int kMaxAdVariables = 16;  // x⁻, x⁺ and time: 15 AD variables
  int num_constraints() const { return kStates3d; }
  template <class T>
  void constraints(const T&, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>&, Vec<T>& psi) const {
    for (int i = 0; i < kStates3d; ++i) psi(i) = xp(i) - xm(i);
  }
};

struct TargetOrbit3d {
  double radius = 0.0, mu = 0.0, cos_inclination = 1.0;
  bool maximise_mass = false;
  int num_constraints() const { return 4; }
  template <class T>
  void constraints(const T&, const Vec<T>& x, const Vec<T>&, const Vec<T>&, Vec<T>& psi) const {
    using std::sqrt;
    const double vc2 = mu / radius, vc = std::sqrt(vc2);
    const T rr = x(0) * x(0) + x(1) * x(1) + x(2) * x(2);
    const T rv = x(0) * x(3) + x(1) * x(4) + x(2) * x(5);
    const T vv = x(3) * x(3) + x(4) * x(4) + x(5) * x(5);
    const T hx = x(1) * x(5) - x(2) * x(4);
    const T hy = x(2) * x(3) - x(0) * x(5);
    const T hz = x(0) * x(4) - x(1) * x(3);
    psi(0) = (rr - radius * radius) / (2.0 * radius);
    psi(1) = rv / radius;
    psi(2) = (vv - vc2) / (2.0 * vc);
    psi(3) = (hz - sqrt(hx * hx + hy * hy + hz * hz) * cos_inclination) / radius;
  }
  template <class T>
  T cost(const T& t, const Vec<T>& x, const Vec<T>&, const Vec<T>&) const {
    T phi = 0.0 * t;
    if (maximise_mass) phi -= x(6);
    return phi;
  }
};

// Geometry of the launch.
double pad_latitude_rad(const Configuration& c);            // geocentric
Eigen::Vector3d pad_position(const Configuration& c);       // R (cos δ, 0, sin δ)
Eigen::Vector3d pad_velocity(const Configuration& c, PadVelocity pad);
Eigen::Matrix<double, kStates3d, 1> launch_state_3d(const Configuration& c, PadVelocity pad);

// Throws std::invalid_argument unless |δ| ≤ i ≤ π − |δ| (δ the pad's
// latitude): a plane through the pad cannot be inclined less than |δ|.
void check_inclination(const Configuration& c, double inclination_rad);

// The two orbit planes through the pad with inclination i cross the pad's
// meridian heading north or south of the east–west line:
// sin A = cos i / cos δ, A from north towards east (inertial, no Earth
// rotation). kNorthward: A = asin(cos i / cos δ) ∈ [−90°, 90°] (north-east
// for prograde orbits, north-west for retrograde); kSouthward: 180° − A.
// They coincide (A = ±90°) at i = |δ| and i = 180° − |δ|.
enum class AzimuthBranch { kNorthward, kSouthward };
double inertial_launch_azimuth(double inclination_rad, double latitude_rad, AzimuthBranch branch);

// A planar-model state (r, σ, u, v, m), flown in the inertial plane through
// the pad (latitude δ) leaving it at azimuth A, as (r, v, m) in the 3-D
// frame: r (cos σ û₀ + sin σ d₀), d₀ = sin A ê₀ + cos A n̂₀ at the pad.
// δ = 0, A = 90° is the equatorial plane (the planar model's σ is then the
// longitude from the pad's meridian).
Eigen::Matrix<double, kStates3d, 1> planar_to_inertial(const Eigen::VectorXd& planar,
                                                       double latitude_rad, double azimuth_rad);

// Inclination (rad) of the osculating orbit of a 3-D state.
double orbit_inclination(const Eigen::VectorXd& x);

// The launch azimuth flown: the heading (rad from north towards east, in
// [0, 2π)) of the velocity relative to the rotating Earth, projected on
// the local horizontal, at the first point (column of x, 3-D states) where
// that horizontal speed reaches min_horizontal_speed_mps — the vertical
// rise before it has no heading. Throws std::invalid_argument when no point
// gets there (pass more points, or a lower speed).
double launch_azimuth(const Environment& env, const Eigen::MatrixXd& x,
                      double min_horizontal_speed_mps = 10.0);
// The same over the first phase of a 3-D trajectory.
double launch_azimuth(const Environment& env, const OcpTrajectory& trajectory,
                      double min_horizontal_speed_mps = 10.0);

// The 3-D statement: the phases of phase_layout(c), free event times (as
// the planar make_problem: guesses from the burn times), burnouts with
// mass drops, optional coast, minimum time or maximum final mass, target
// orbit of inclination `inclination_rad` and radius `target_radius_m`
// (c.mission.target_radius_m is not used). Throws std::invalid_argument for
// an invalid configuration, an unreachable inclination, or a target radius
// not above the pad.
OcpProblem make_problem_3d(const Configuration& c, const Ascent3dOptions& options,
                           double inclination_rad, double target_radius_m);

}  // namespace libopt::vls
