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
// fixed or free. Static parameters p are fixed problem data here.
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
};

// A first guess of one phase's states (physical units) on a mesh of the
// normalised phase time τ ∈ [0, 1]; solvers take it to start from.
struct StateGuess {
  Eigen::VectorXd tau;
  Eigen::MatrixXd x;  // states × tau.size()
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
  void set_parameters(Eigen::VectorXd values) { parameters_ = std::move(values); }
  void set_time_scale(double s) { time_scale_ = s; }
  void set_cost_scale(double s) { cost_scale_ = s; }

  int num_phases() const { return static_cast<int>(phases_.size()); }
  int num_events() const { return num_phases() + 1; }
  const PhaseModel& phase(int k) const { return *phases_[k].model; }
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
  double time_scale_ = 1.0;
  double cost_scale_ = 1.0;
};

}  // namespace libopt
