#pragma once
// Direct transcription of a multi-phase OcpProblem (libopt/ocp.h) into a
// sparse NLP, solved by Ipopt.
//
// Scheme: separated Hermite–Simpson on each phase's normalised time
// τ ∈ [0, 1], in the solvers' scaled variables (libopt/scaling.h). The NLP
// variables are the scaled states and the controls at the mesh nodes and at
// the interval midpoints, and the free event times (scaled). Per interval
//   x̃_{j+1} − x̃_j − Δ/6 (f̃_j + 4 f̃_m + f̃_{j+1}) = 0        (Simpson)
//   x̃_m − (x̃_j + x̃_{j+1})/2 − Δ/8 (f̃_j − f̃_{j+1}) = 0     (Hermite)
// with Δ = Δτ (t̃_{k+1} − t̃_k); path constraints g ≤ 0 at nodes and
// midpoints; event constraints ψ̃_e = 0 (linkage with jumps); bounds on
// states, controls and free times; J̃ = Σ φ̃_e + Σ Simpson(L̃).
// Free static parameters (ParameterKind::kFree) are NLP variables too,
// p̃ = p / ParameterSpec::scale within [lower, upper] / scale, starting
// from the statement's value; every point and event depends on them.
// The constraint Jacobian and the Lagrangian Hessian are exact, assembled
// from the AD per-point and per-event blocks on a sparsity pattern built
// once per mesh.
//
// Costate estimates: with the defects in this integrated form, the scaled
// costate at interval midpoint m_j is λ̃ ≈ −μ_j (μ_j the Simpson-defect
// multipliers); node values are interpolated between midpoints, and the
// phase ends come from the event conditions λ̃(t_e⁺) = −∂Φ̃_e/∂x̃⁺,
// λ̃(t_e⁻) = ∂Φ̃_e/∂x̃⁻ with Φ̃_e = φ̃_e + ν̃_eᵀψ̃_e, ν̃_e the event-constraint
// multipliers — the same conventions as IndirectMpbvp (libopt/indirect.h).
//
// Mesh refinement: the error estimate of an interval is the defect of the
// cubic Hermite state interpolant (with the quadratic control interpolant)
// at the quarter points, integrated over the interval in scaled units;
// intervals above the target are split and the NLP is re-solved from the
// interpolated solution.
//
// Path-constrained arcs (corner-aware refinement): where a path constraint
// switches between active (g ≥ −active_tolerance) and inactive, the
// control has a corner that no polynomial piece resolves, and the error
// estimate of the interval holding it falls only slowly with its length.
// The intervals around each detected junction are split until they are no
// longer than `corner_resolution` (a fraction of the phase); from then on
// their estimate no longer drives refinement (it is reported apart as
// corner_error_estimate). Optionally (state_constraints_at_nodes), pure
// state constraints (no control derivative at any point of the first
// guess) are enforced at the mesh nodes only: imposed at the midpoints
// too, they fix both controls of every interval on a constrained arc of
// first order, which can leave an undamped node/midpoint oscillation of
// the control ("ringing").
// Refinement stops after max_refinements or before exceeding max_nodes
// (kMeshLimit, with the solution of the last mesh).
//
// Ipopt's output goes through a journal to `log` only (never to stdout).

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/indirect.h"
#include "libopt/logging.h"
#include "libopt/mpbvp.h"
#include "libopt/ocp.h"
#include "libopt/status.h"

namespace libopt {

enum class DirectScheme {
  kHermiteSimpson,  // separated form, fourth order
};
std::string to_string(DirectScheme scheme);

struct DirectOptions {
  DirectScheme scheme = DirectScheme::kHermiteSimpson;
  int nodes = 21;                 // mesh nodes per phase (≥ 2)
  std::vector<int> phase_nodes;   // per phase; overrides `nodes` when not empty
  double tolerance = 1e-8;        // Ipopt tol and constr_viol_tol (scaled NLP)
  int max_iterations = 3000;      // Ipopt iterations per mesh
  bool exact_hessian = true;      // false: Ipopt's limited-memory quasi-Newton
  bool mesh_refinement = true;
  double mesh_tolerance = 1e-6;   // target of the error estimate (scaled states)
  int max_refinements = 10;
  int max_nodes = 5000;           // all phases together
  bool corner_refinement = true;  // bracket path-constraint junctions (see above)
  double corner_resolution = 1e-3;  // junction intervals down to this τ length
  double active_tolerance = 1e-6;   // g ≥ −this: the constraint is active
  // Pure state path constraints at the mesh nodes only (off by default:
  // the midpoints then go unchecked, and on the VLS q arc it does not stop
  // the ringing, see docs/vls-ascent.md).
  bool state_constraints_at_nodes = false;
  // When the exact-Hessian solve of the first mesh ends infeasible, retry
  // with the limited-memory Hessian (a poor first guess can mislead
  // Newton). false: report kInfeasible at once (a caller that has its own
  // evidence for infeasibility, e.g. a minimum-violation solve, and a budget).
  bool retry_infeasible = true;
  // Upper bound of Ipopt's barrier parameter μ (its mu_max); 0: Ipopt's
  // own (1e5). For a start already near a solution, e.g. the converged
  // solution of a neighbouring problem: Ipopt's adaptive μ rule may pick a
  // μ of order one on the first iterations, and the barrier then pushes
  // such a start far off (on a second-order state constraint, into a
  // distant local optimum). libopt::solve's control-rate form uses 1e-3.
  double max_barrier_parameter = 0.0;
  // A second barrier rule for the first mesh (off by default). Ipopt's
  // adaptive μ rule, used by default, is fastest where it works, but on
  // hard cold starts its path is chaotic: the five-phase 3-D VLS ascent
  // from its cold-start guess took 28 to 494 iterations (one failing) for
  // target orbits 5 to 40 km apart, and the monotone rule
  // (Fiacco–McCormick) was fast on every case where the adaptive one was
  // slow (and slow on others). With N > 0 the first mesh's solve (not a
  // warm start after a refinement) gets N iterations with the adaptive
  // rule; if it has not converged by then it starts again from the same
  // point with the monotone rule and the full max_iterations, and if that
  // does not converge either, once more with the adaptive rule and the
  // full budget (the path without restarts). A restart can end at another
  // local optimum: on the planar VLS ascent under a 45 kPa cap, N = 40
  // gave t_f = 330.517 s instead of 330.508 s, hence off by default
  // (vls_ascent's 3-D cold starts use 40: docs/sweep.md). Ignored when
  // ipopt_string_options sets mu_strategy or ipopt_integer_options sets
  // max_iter (the caller's rule, or a budget that would override the
  // cap). Counted in DirectSummary::barrier_restarts.
  int barrier_restart_iterations = 0;
  // Threads evaluating the points of the transcription (their functions,
  // first and second derivatives) in Ipopt's callbacks: the caller and
  // threads − 1 workers; 0: one per hardware thread. The values, and so
  // Ipopt's iterates, are the same bit for bit for any count: every point
  // is evaluated alone and the sums over points are taken in point order
  // on the calling thread. Each kind of evaluation (first order, Hessian)
  // is timed on its first calls with and without the workers and then runs
  // the faster way: on small problems (the orbit transfer, 20 µs an
  // evaluation) handing out work costs more than it saves. The problem's functions must be safe to call
  // concurrently (as for multiple shooting): const, no shared mutable
  // state. Ipopt itself (MUMPS) stays on the calling thread.
  int threads = 1;
  int print_level = 0;            // Ipopt print_level (0..12), sent to `log`
  LogCallback log;
  // Ipopt options by name (https://coin-or.github.io/Ipopt/OPTIONS.html),
  // applied after the ones this adapter sets, which are: tol and
  // constr_viol_tol = `tolerance`, max_iter = `max_iterations`,
  // hessian_approximation (exact | limited-memory), mu_strategy = adaptive,
  // mu_max = `max_barrier_parameter` (when set),
  // mumps_mem_percent = 100, min_refinement_steps = 0, print_level = 0 and
  // sb = yes (output goes to `log`); after a mesh refinement
  // warm_start_init_point = yes with the warm_start_*_push/frac = 1e-9 and
  // mu_init = 1e-7. A name or value Ipopt refuses gives kInvalidInput.
  std::map<std::string, std::string> ipopt_string_options;
  std::map<std::string, double> ipopt_numeric_options;
  std::map<std::string, int> ipopt_integer_options;
  // Checks the options; on failure returns false and says why.
  bool validate(std::string* why) const;
};

struct DirectSummary {
  Status status = Status::kSolverFailure;
  std::string message;
  std::string ipopt_status;        // Ipopt's return code name of the last solve
  int iterations = 0;              // Ipopt iterations over all meshes
  int last_iterations = 0;         // of the last mesh
  // Ipopt's evaluation counts over all meshes and retries: constraint
  // functions g, their Jacobian, and the Lagrangian Hessian.
  int constraint_evaluations = 0, jacobian_evaluations = 0, hessian_evaluations = 0;
  double objective = 0.0;          // J, physical
  double constraint_violation = 0.0;  // max |c| of the scaled NLP (last solve)
  int refinements = 0;
  int mesh_nodes = 0;              // final, all phases (nodes, not midpoints)
  int variables = 0, constraints = 0;  // of the final NLP
  double error_estimate = 0.0;     // max over intervals, final mesh (resolved corners apart)
  bool mesh_converged = false;     // error_estimate ≤ mesh_tolerance, junctions resolved
  int junction_intervals = 0;      // final mesh: intervals bracketing a path-constraint junction
  double corner_error_estimate = 0.0;  // max over those once resolved (not held to the target)
  int node_only_path_constraints = 0;  // pure state constraints enforced at the nodes only
  bool hessian_fallback = false;   // the exact-Hessian solve failed: quasi-Newton used
  int barrier_restarts = 0;        // first-mesh restarts with another μ rule (DirectOptions)
  int threads = 1;                 // evaluating the points (DirectOptions::threads resolved)
  std::string hessian_fallback_reason;
  double wall_time_s = 0.0;
  // Where wall_time_s went (steady_clock, summed over meshes and retries):
  // evaluation: Ipopt's callbacks evaluating f, ∇f, g, the constraint
  // Jacobian and the Lagrangian Hessian (the problem's functions, their AD
  // derivatives and the sparse assembly of the values); ipopt: the rest of
  // each Ipopt solve (its linear algebra — MUMPS analysis, factorisations,
  // solves —, line search, setup); mesh: the error estimates and each
  // refinement (new mesh, its transcription and sparsity pattern, the
  // solution and multipliers interpolated onto it). The remainder is the
  // first transcription, the start point and the result's assembly.
  double evaluation_time_s = 0.0, ipopt_time_s = 0.0, mesh_time_s = 0.0;
  std::string brief_report() const;
  std::string full_report() const;
};

// One phase of a direct solution, at all collocation points in time order
// (nodes and interval midpoints).
struct DirectPhaseTrajectory {
  Eigen::VectorXd tau;      // normalised phase time
  Eigen::VectorXd t;        // s (physical)
  Eigen::MatrixXd x;        // states × points, physical
  Eigen::MatrixXd u;        // controls × points
  Eigen::MatrixXd lambda;   // costate estimates, physical (∂J/∂x)
  Eigen::VectorXd node_tau; // the mesh nodes (a subset of tau)
};

struct DirectResult {
  Status status = Status::kSolverFailure;  // = summary.status
  std::vector<DirectPhaseTrajectory> phases;
  Eigen::VectorXd event_times;             // s
  std::vector<Eigen::VectorXd> nu;         // ν̃ per event (scaled, as IndirectMpbvp's P)
  std::vector<Eigen::VectorXd> nu_physical;  // ν per event (physical ψ and J)
  // Free parameters (OcpProblem::free_parameters() order), physical, and
  // the multipliers of their bounds: ∂J/∂p at the solution is
  // −bound_multiplier (physical J per unit p; 0 unless a bound is active).
  Eigen::VectorXd free_parameters;
  Eigen::VectorXd free_parameter_bound_multipliers;
  DirectSummary summary;
};

// Solves `problem` by direct transcription. `guess` (one StateGuess per
// phase, physical states on τ ∈ [0, 1]) may be null: states are then
// interpolated linearly between boundary values that satisfy the event
// constraints in the least-squares sense (from the middle of the bounds),
// controls are the middle of their bounds (or 0 clamped into them). A
// guess with controls (StateGuess::u) starts the controls from them.
// Invalid problems or options give kInvalidInput with a message.
DirectResult solve_direct(const OcpProblem& problem, const std::vector<StateGuess>* guess,
                          const DirectOptions& options = {});

// A direct solution in the indirect path's trajectory form, for the checks
// both share (re-simulation of the control, reports, plots). There is no
// Hamiltonian on the direct path: H, H_uu and max |H| are NaN.
OcpTrajectory to_trajectory(const DirectResult& direct);

// The one-call handoff: a direct solution as the initial guess of the
// indirect MPBVP (y = (x̃, λ̃) at all collocation points, P = [free event
// times scaled; ν̃ per event]) for solve_collocation / solve_shooting.
// Throws std::invalid_argument when `direct` does not fit `indirect`.
MpbvpSolution to_indirect_guess(const IndirectMpbvp& indirect, const DirectResult& direct);

}  // namespace libopt
