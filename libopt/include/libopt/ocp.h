#pragma once
// A multi-phase optimal-control problem, stated once:
//
//   minimise  Σ_e φ_e(t_e, x(t_e⁻), x(t_e⁺), p) + Σ_k ∫ L_k(t, x, u, p) dt
//   subject to, in phase k on [t_k, t_{k+1}]:  x' = f_k(t, x, u, p),
//              u_lower ≤ u ≤ u_upper,  g_k(t, x, u, p) ≤ 0 (direct path),
//   and at every event e = 0..N:  ψ_e(t_e, x(t_e⁻), x(t_e⁺), p) = 0.
//
// Phase k runs from event k to event k+1; event 0 is the start, event N the
// end, the others are interfaces (linkage with jumps). Event times are
// fixed or free. Static parameters p (see ParameterSpec) are fixed problem
// data, a homotopy parameter a solve strategy may continue along, or free
// design parameters to optimise.
//
// Scaling: solvers work on non-dimensional variables t̃ = t / time_scale,
// x̃ = x / state_scale, J̃ = J / cost_scale, ψ̃ = ψ / constraint_scale. The
// user's functions always see physical values.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/event.h"
#include "libopt/phase.h"

namespace libopt {

struct EventTime {
  bool free = false;
  double value = 0.0;  // the fixed time, or the initial guess of a free one
  double lower = -std::numeric_limits<double>::infinity();  // bounds of a free time
  double upper = std::numeric_limits<double>::infinity();
  static EventTime fixed(double t) { return {false, t}; }
  static EventTime free_time(double guess,
                             double lower = -std::numeric_limits<double>::infinity(),
                             double upper = std::numeric_limits<double>::infinity()) {
    return {true, guess, lower, upper};
  }
};

struct PhaseOptions {
  std::string name;                              // e.g. "stage 1"
  std::vector<std::string> state_names;          // for reports and CSV headers
  std::vector<std::string> control_names;
  Eigen::VectorXd state_scale;                   // typical magnitudes; empty: ones
  Eigen::VectorXd control_lower, control_upper;  // empty: unbounded
  Eigen::VectorXd state_lower, state_upper;      // direct path only; empty: unbounded
  // Indirect path: controls that are angles (period 2π). The control solve
  // then searches the whole circle when Newton from the guess fails.
  std::vector<bool> angle_controls;
  // Groups of controls that form a unit vector, |u_g| = 1 (e.g. {{0, 1, 2}}:
  // a thrust direction; {{0, 1}} in the plane). Each group has at least
  // two distinct controls, groups are disjoint, and grouped controls have
  // no finite box bounds and are not angle controls (the sphere is their
  // admissible set). The direct path adds |u_g|² − 1 = 0 at every point;
  // the indirect path minimises H̃ over the sphere (−b/|b| when H̃ = bᵀu_g
  // + …, Newton on the sphere otherwise); see docs/solve.md.
  std::vector<std::vector<int>> unit_vector_controls;
};

// A first guess of one phase's states (physical units) on a mesh of the
// normalised phase time τ ∈ [0, 1]; solvers take it to start from.
struct StateGuess {
  Eigen::VectorXd tau;
  Eigen::MatrixXd x;  // states × tau.size()
  Eigen::MatrixXd u;  // controls × tau.size(); empty: the solver's own control guess
};

// One static parameter p_i, seen by every phase and event function.
enum class ParameterKind {
  kFixed,     // problem data
  kHomotopy,  // problem data along which a strategy may continue: from
              // homotopy_start (an easy problem, e.g. no aerodynamic forces)
              // to `value` (the problem as stated)
  kFree,      // a design variable to optimise, within [lower, upper]
};
std::string to_string(ParameterKind kind);  // "fixed", "homotopy", "free"

struct ParameterSpec {
  std::string name;                 // for reports ("aero_scale", "p1_kg")
  double value = 0.0;               // the value (fixed, homotopy), or the guess (free)
  ParameterKind kind = ParameterKind::kFixed;
  double lower = -std::numeric_limits<double>::infinity();  // kFree
  double upper = std::numeric_limits<double>::infinity();
  double scale = 1.0;               // typical magnitude (kFree)
  double homotopy_start = 0.0;      // kHomotopy

  static ParameterSpec fixed(std::string name, double value) {
    return {std::move(name), value, ParameterKind::kFixed};
  }
  static ParameterSpec homotopy(std::string name, double value, double start) {
    ParameterSpec s{std::move(name), value, ParameterKind::kHomotopy};
    s.homotopy_start = start;
    return s;
  }
  static ParameterSpec free(std::string name, double guess, double lower, double upper,
                            double scale = 1.0) {
    return {std::move(name), guess, ParameterKind::kFree, lower, upper, scale};
  }
};

struct EventOptions {
  std::string name;                 // e.g. "staging 1"
  Eigen::VectorXd constraint_scale; // typical magnitudes of ψ; empty: ones
};

class OcpProblem {
 public:
  // Appends a phase; returns its index. Event count grows with it.
  int add_phase(std::shared_ptr<const PhaseModel> model, PhaseOptions options = {});
  // Sets the statement of event `index` (0 .. num_phases()).
  void set_event(int index, std::shared_ptr<const EventModel> model, EventTime time,
                 EventOptions options = {});
  // Replaces the event's time (fixed value, or the guess and bounds of a
  // free time), e.g. to start from a guess's event times.
  void set_event_time(int index, EventTime time);
  // Static parameters, in the order added; p(i) in the user's functions.
  int add_parameter(ParameterSpec spec);
  // Shorthand: every entry a fixed, unnamed parameter (replaces all).
  void set_parameters(const Eigen::VectorXd& values);
  // Sets the value of parameter i (e.g. a homotopy step, a free parameter's guess).
  void set_parameter_value(int index, double value);
  // Makes parameter i fixed problem data at `value` (e.g. a free parameter
  // held at an active bound, or at a perturbed value for a sensitivity check).
  void fix_parameter(int index, double value);
  void set_time_scale(double s) { time_scale_ = s; }
  void set_cost_scale(double s) { cost_scale_ = s; }

  int num_phases() const { return static_cast<int>(phases_.size()); }
  int num_events() const { return num_phases() + 1; }
  const PhaseModel& phase(int k) const { return *phases_[k].model; }
  // The shared phase statement itself (to reuse it, e.g. libopt/multi_arc.h).
  const std::shared_ptr<const PhaseModel>& phase_model(int k) const { return phases_[k].model; }
  const PhaseOptions& phase_options(int k) const { return phases_[k].options; }
  int num_states(int k) const { return phases_[k].model->num_states(); }
  int num_controls(int k) const { return phases_[k].model->num_controls(); }
  const EventModel& event(int e) const { return *events_[e].model; }
  // The shared statement itself (to wrap it, e.g. libopt/relaxation.h).
  const std::shared_ptr<const EventModel>& event_model(int e) const { return events_[e].model; }
  const EventOptions& event_options(int e) const { return events_[e].options; }
  const EventTime& event_time(int e) const { return events_[e].time; }
  bool has_event(int e) const { return events_[e].model != nullptr; }
  const Eigen::VectorXd& parameters() const { return parameters_; }
  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  const ParameterSpec& parameter(int i) const { return parameter_specs_[i]; }
  std::string parameter_name(int i) const;  // "p<i>" when none was given
  // Index of the homotopy parameter (at most one), or −1.
  int homotopy_parameter() const;
  // Indices of the free parameters, in order.
  std::vector<int> free_parameters() const;
  double time_scale() const { return time_scale_; }
  double cost_scale() const { return cost_scale_; }
  // State scale of phase k (ones when not given).
  Eigen::VectorXd state_scale(int k) const;
  Eigen::VectorXd constraint_scale(int e) const;
  // Names for reports ("x0", ... when none were given).
  std::string state_name(int k, int i) const;
  std::string control_name(int k, int i) const;
  std::string event_name(int e) const;

  // Checks the statement: every event set, dimensions consistent, scales
  // positive and finite, bounds ordered, times finite. Returns an empty
  // string when valid, else a message saying what to change.
  std::string validate() const;

 private:
  struct PhaseEntry {
    std::shared_ptr<const PhaseModel> model;
    PhaseOptions options;
  };
  struct EventEntry {
    std::shared_ptr<const EventModel> model;
    EventTime time;
    EventOptions options;
  };
  std::vector<PhaseEntry> phases_;
  std::vector<EventEntry> events_{1};
  Eigen::VectorXd parameters_;
  std::vector<ParameterSpec> parameter_specs_;
  double time_scale_ = 1.0;
  double cost_scale_ = 1.0;
};

}  // namespace libopt
