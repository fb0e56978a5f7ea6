#pragma once
// The Hermite–Simpson NLP of an OcpProblem (see libopt/solvers/direct.h):
// variable/constraint layout, bounds, values, exact sparse first and second
// derivatives. Depends on Eigen only (no Ipopt), so tests can check it
// against finite differences. Const after construction: evaluations write
// only to their outputs and to the caller-owned Workspace.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "libopt/event.h"
#include "libopt/ocp.h"
#include "libopt/phase.h"
#include "libopt/scaling.h"
#include "libopt/solvers/task_pool.h"

namespace libopt::direct_internal {

// The points of every phase are evaluated on `pool` when one is set (see
// DirectOptions::threads): each point's evaluation writes only its own
// slot, and everything summed over points (objective, gradient, Hessian) is
// summed afterwards in point order on the calling thread, so the values do
// not depend on the thread count, bit for bit. Whether the pool pays
// depends on the problem: handing out work costs some 10 µs, while an
// evaluation takes from 20 µs (the orbit transfer, slower on 2 threads) to
// milliseconds (the 3-D ascent's Hessian). So each kind of evaluation is
// timed both ways on its first calls of a solve and then runs the faster
// way (one gate per kind, kept across the solve's meshes); which way it
// runs never changes a value.
struct PoolGate {
  static constexpr int kTrials = 2;  // timed calls each way (the faster of each kept)
  TaskPool* pool = nullptr;          // null: always serial
  bool always = false;               // the pool from the first call (tests)
  int calls = 0;
  double serial_s = 1e300, parallel_s = 1e300;
  TaskPool* use() const {
    if (!pool || always) return pool;
    if (calls < kTrials) return nullptr;
    if (calls < 2 * kTrials) return pool;
    return parallel_s < serial_s ? pool : nullptr;
  }
  // After a call that ran the way use() said, in `seconds`.
  void observe(double seconds) {
    if (!pool || always || calls >= 2 * kTrials) return;
    double& best = calls < kTrials ? serial_s : parallel_s;
    best = std::min(best, seconds);
    ++calls;
  }
};

// The gates of one solve: first-order evaluations (with the Jacobian's
// interval blocks) and Lagrangian Hessians.
struct EvaluationPools {
  PoolGate first, hessian;
};

// Per-solve evaluation memory (first-order point and event evaluations).
struct Workspace {
  PoolGate* pool = nullptr;  // for the points' evaluations and the Jacobian's blocks (null: serial)
  std::vector<std::vector<PhaseEvaluation>> points;  // [phase][point]
  std::vector<EventEvaluation> events;
  std::vector<Eigen::VectorXd> x_minus, x_plus;  // event states, per event
  Eigen::VectorXd parameters;                    // all of the statement's, at x
  std::vector<double> ta, tb, durations;         // per phase: end times, t_b − t_a
  bool valid = false;  // evaluations belong to the current x
  bool finite = true;
  // Where the first non-finite value of the current x came from: phase,
  // point (τ, t) and function, or the event ("" while everything is finite).
  std::string non_finite;
};

// One column of a point's map from its local variables to the rows of Ψ
// (point_hessian): weight · row (+ weight2 · row2 when row2 ≥ 0).
struct MapColumn {
  int row;
  double weight;
  int row2;
  double weight2;
};

// One worker's memory for a point's Lagrangian Hessian.
struct PointHessianScratch {
  PhaseEvaluation point;
  PhaseWeights weights;
  Eigen::VectorXd beta;
  Eigen::RowVectorXd s;
  Eigen::MatrixXd Psi, PsiE;
  std::vector<MapColumn> map;
};

// Memory of the Hessian evaluation, kept across calls so that the
// callback does not allocate once the sizes are known (as Workspace for the
// others: tests/solvers/direct/callback_allocations.cc counts).
struct HessianScratch {
  PoolGate* pool = nullptr;  // null: serial
  // [worker][phase]: per phase, so that its matrices keep their sizes.
  std::vector<std::vector<PointHessianScratch>> workers;
  std::vector<std::vector<Eigen::MatrixXd>> local;  // [phase][point]: its block on its local variables
  std::vector<std::vector<char>> finite;            // [phase][point]
  std::vector<EventEvaluation> events;            // per event (their sizes differ)
  std::vector<Eigen::VectorXd> x_minus, x_plus;  // per event
  std::vector<Eigen::VectorXd> nu;  // per event: its constraints' multipliers
  Eigen::VectorXd parameters;
  Eigen::MatrixXd event_local;
  std::vector<int> pick;  // an event's local variables among its derivative columns
};

// Multipliers to start Ipopt from (warm_start_init_point): the constraint
// multipliers and the lower/upper bound multipliers of every variable.
struct WarmStart {
  Eigen::VectorXd lambda, z_lower, z_upper;
};

// `angle` shifted by a multiple of 2π to lie within π of `reference`.
double unwrap_near(double angle, double reference);

// Per phase and path constraint: true where the constraint is enforced at
// the mesh nodes only (its interval-midpoint rows get no bounds).
using PathMask = std::vector<std::vector<bool>>;

class Transcription {
 public:
  // `node_tau[k]`: increasing mesh nodes of phase k, from 0 to 1.
  // `node_only` (empty: none): path constraints enforced at the nodes only.
  Transcription(const OcpProblem& problem, std::vector<Eigen::VectorXd> node_tau,
                PathMask node_only = {});

  int num_phases() const { return static_cast<int>(phases_.size()); }
  int num_variables() const { return nvar_; }
  int num_constraints() const { return ncon_; }
  int jacobian_nonzeros() const { return static_cast<int>(jac_row_.size()); }
  int hessian_nonzeros() const { return static_cast<int>(hess_row_.size()); }

  // Layout.
  int num_nodes(int k) const { return static_cast<int>(phases_[k].tau_nodes.size()); }
  int num_points(int k) const { return 2 * num_nodes(k) - 1; }
  const Eigen::VectorXd& node_tau(int k) const { return phases_[k].tau_nodes; }
  double point_tau(int k, int i) const { return phases_[k].tau_points(i); }
  int state_index(int k, int i) const { return phases_[k].offset + i * phases_[k].nz; }
  int control_index(int k, int i) const { return state_index(k, i) + phases_[k].n; }
  int time_variable(int e) const { return time_var_[e]; }  // −1: fixed
  // Free static parameters: variable of the j-th free parameter (scaled
  // p̃ = p / ParameterSpec::scale, in OcpProblem::free_parameters() order).
  int num_free_parameters() const { return static_cast<int>(free_.size()); }
  int parameter_variable(int j) const { return param_var_[j]; }
  // All the statement's parameters (physical) at the iterate x (into *p:
  // no allocation once it has the size).
  Eigen::VectorXd parameters(const double* x) const;
  void parameters(const double* x, Eigen::VectorXd* p) const;
  int simpson_row(int k, int j) const { return phases_[k].defect_row + 2 * j * phases_[k].n; }
  int hermite_row(int k, int j) const { return simpson_row(k, j) + phases_[k].n; }
  int path_row(int k, int i) const { return phases_[k].path_row + i * phases_[k].ng; }
  // Rows |u_g|² − 1 = 0 of point i's unit-norm groups (PhaseOptions::unit_vector_controls).
  int unit_row(int k, int i) const {
    return phases_[k].unit_row + i * static_cast<int>(phases_[k].groups.size());
  }
  int event_row(int e) const { return event_row_[e]; }
  double scaled_event_time(const double* x, int e) const;
  const ScaledPhase& scaled_phase(int k) const { return phases_[k].sp; }
  const ScaledEvent& scaled_event(int e) const { return events_[e]; }
  std::string constraint_name(int row) const;

  void bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;

  // Evaluations; false when a function is not finite.
  bool evaluate_first(const double* x, Workspace* ws) const;
  bool objective(const double* x, Workspace* ws, double* f) const;
  bool objective_gradient(const double* x, Workspace* ws, double* grad) const;
  bool constraints(const double* x, Workspace* ws, double* g) const;
  void jacobian_structure(int* rows, int* cols) const;
  bool jacobian_values(const double* x, Workspace* ws, double* values) const;
  void hessian_structure(int* rows, int* cols) const;  // lower triangle
  // `scratch` null: a temporary one.
  bool hessian_values(const double* x, double obj_factor, const double* lambda, double* values,
                      HessianScratch* scratch = nullptr) const;

  // Initial point: states from `guess` (physical; null → automatic), the
  // controls from their bounds, free times from the problem.
  Eigen::VectorXd initial_point(const std::vector<StateGuess>* guess) const;
  // `x` of `other` (a solution on another mesh of the same problem)
  // interpolated onto this mesh (Hermite states, quadratic controls).
  Eigen::VectorXd interpolate_from(const Transcription& other, const Eigen::VectorXd& x) const;
  // The multipliers of `other`'s solution on this mesh. Per point they are
  // densities in τ times the local quadrature weight: Simpson-defect
  // multipliers are costates (mesh-independent), Hermite-defect ones scale
  // with the interval, path and bound multipliers with the point's Simpson
  // weight; they are interpolated linearly in τ as such densities. Event,
  // duration and time-bound multipliers carry over unchanged.
  WarmStart interpolate_multipliers(const Transcription& other, const WarmStart& from) const;
  // Error estimate per interval of phase k (see direct.h); max over all in *max.
  std::vector<Eigen::VectorXd> error_estimate(const double* x, double* max) const;
  bool node_only(int k, int c) const;
  const PathMask& node_only_mask() const { return node_only_; }
  // The path constraints that depend on no control at any point of x (their
  // control derivatives are all exactly zero): pure state constraints.
  PathMask state_only_path_constraints(const double* x) const;
  // Per phase, the intervals next to a junction of a path-constraint arc:
  // some constraint is active (g ≥ −active_tolerance at an enforced point)
  // at one end of an interval and not at the other; the intervals either
  // side of such an interval are flagged too, since a tangential entry can
  // make the last node before the arc look active.
  std::vector<std::vector<bool>> junction_intervals(const double* x, double active_tolerance) const;
  // Scaled costate estimates at every point of phase k, and ν̃ per event,
  // from the constraint multipliers.
  void costates(const double* x, const double* lambda, std::vector<Eigen::MatrixXd>* costate,
                std::vector<Eigen::VectorXd>* nu) const;

 private:
  struct Phase {
    explicit Phase(ScaledPhase scaled) : sp(std::move(scaled)) {}
    ScaledPhase sp;
    Eigen::VectorXd tau_nodes, tau_points;
    int n = 0, m = 0, ng = 0, nz = 0;
    int offset = 0;               // first variable
    int t0 = -1, t1 = -1;         // time variables of the ends (−1: fixed)
    int defect_row = 0, path_row = 0, unit_row = 0, order_row = -1;
    int jac_defect = 0, jac_path = 0, jac_unit = 0, jac_order = 0;  // first nonzero of each group
    std::vector<std::vector<int>> groups;  // unit-norm control groups
    std::vector<std::vector<int>> hess_point;  // per point: nonzero index per local pair
    Eigen::VectorXd lower, upper;  // of z = (x̃, u) per point
  };
  // "phase k (name) point i (node, tau = …, t = … s): dynamics not finite".
  std::string describe_non_finite(int k, int i, double t, const PhaseEvaluation& ev) const;
  // Variables of a point's local block (z, free end times, free parameters).
  std::vector<int> point_locals(int k, int i) const;
  std::vector<int> event_locals(int e) const;
  void phase_times(int k, const double* x, double* ta, double* tb) const;
  void event_states(int e, const double* x, Eigen::VectorXd* xm, Eigen::VectorXd* xp) const;
  // f(worker, k, i) for every point i of every phase k, in chunks on
  // `pool` (null: in order on this thread, worker 0), with the parameters
  // `p` active on each thread.
  template <class F>
  void for_each_point(TaskPool* pool, const Eigen::VectorXd& p, F&& f) const;
  // f(worker, k, j) for every interval j of every phase k, likewise (no
  // parameters set: for work on evaluations already made).
  template <class F>
  void for_each_interval(TaskPool* pool, F&& f) const;
  // The two above over items numbered per phase from first[k] (first.back():
  // all); `p` null: no ParameterOverride.
  template <class F>
  void for_each_item(TaskPool* pool, const std::vector<int>& first, const Eigen::VectorXd* p, F&& f) const;
  // Point i of phase k's Lagrangian-Hessian block on its local variables
  // (point_locals) into *local; false when not finite.
  bool point_hessian(int k, int i, const double* x, double obj_factor, const double* lambda,
                     const Eigen::VectorXd& p, PointHessianScratch* sc, Eigen::MatrixXd* local) const;
  // Simpson weight of point i of phase k per unit phase duration.
  double point_weight(int k, int i) const;
  // Interpolants of phase k's solution at τ (scaled states, controls).
  void interpolate(int k, const double* x, double tau, Eigen::VectorXd* xs,
                   Eigen::VectorXd* u, Eigen::VectorXd* dxs_dtau) const;
  // Scales each unit-norm group of phase k's controls `u` to norm 1.
  void normalize_groups(int k, double* u) const;

  const OcpProblem* problem_;
  PathMask node_only_;
  std::vector<Phase> phases_;
  std::vector<ScaledEvent> events_;
  std::vector<int> time_var_, event_row_, jac_event_;
  std::vector<int> free_, param_var_;  // free parameter indices, their variables
  Eigen::VectorXd param_scale_;        // ParameterSpec::scale of each free parameter
  std::vector<std::vector<int>> hess_event_, event_locals_;  // per event
  // Per phase, its first point / interval among all phases' (and the total).
  std::vector<int> first_point_, first_interval_;
  int nvar_ = 0, ncon_ = 0;
  std::vector<int> jac_row_, jac_col_, hess_row_, hess_col_;
};

}  // namespace libopt::direct_internal
