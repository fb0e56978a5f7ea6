#pragma once
// Multiple-shooting back-end for the MPBVP (libopt/mpbvp.h), interchangeable
// with the collocation back-end (libopt/solvers/collocation.h).
//
// Each phase k is split into S equal segments [τ_j, τ_{j+1}] of τ ∈ [0, 1].
// The unknowns are the segment start states s_{k,j} and the parameters P;
// the equations are the continuity conditions φ_{k,j}(s_{k,j}, P) − s_{k,j+1}
// = 0 at the junctions inside a phase, and the MPBVP boundary residual
// g(s_{k,0}, φ_{k,S−1}(s_{k,S−1}, P), P) = 0. φ is the flow of y' = F_k(τ, y, P)
// computed by SUNDIALS CVODES (Adams–Moulton by default, tight tolerances);
// its Jacobian blocks ∂φ/∂s and ∂φ/∂P come from CVODES' forward sensitivity
// module driven by the exact ∂F/∂y and ∂F/∂P of Mpbvp::rhs. The sparse
// system is solved by the damped Newton method of libopt::newton.
//
// Segments are integrated in parallel on a pool of std::threads. Every
// segment integration is a pure function of (segment, start state, P,
// options): each runs in fresh CVODES memory created in the worker thread
// (which owns its SUNContext), writes only its own result slot, and results
// are combined in segment order — so the result is bit-for-bit the same for
// any thread count.
//
// No SUNDIALS header leaks from here; the library never prints (CVODES'
// messages are routed into the summary).

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/status.h"

namespace libopt {

enum class ShootingIntegrator {
  kAdams,  // Adams–Moulton, orders 1–12: fewest steps at tight tolerances (non-stiff)
  kBdf,    // BDF, orders 1–5: for stiff segment dynamics
};

// "adams" / "bdf".
std::string to_string(ShootingIntegrator integrator);

struct ShootingOptions {
  int segments_per_phase = 8;
  // Threads integrating segments (the calling thread is one of them);
  // 0: std::thread::hardware_concurrency(). Never changes the result.
  int threads = 1;
  ShootingIntegrator integrator = ShootingIntegrator::kAdams;
  // CVODES tolerances in the MPBVP's (scaled) variables.
  double rtol = 1e-12;
  double atol = 1e-12;
  // Include the sensitivities in CVODES' local error test (with rtol,
  // atol). Off by default: the step sequence is then set by the states
  // alone, so the states of a Jacobian evaluation are those of a residual
  // evaluation and Newton's last step solves the same residual it reports
  // (≈ 1e-13 instead of ≈ 1e-11 with it on), at ~25% fewer steps; the
  // sensitivities are still integrated on those (tight) steps by the
  // staggered corrector.
  bool sensitivity_error_control = false;
  long max_steps = 50000;  // CVODES steps per segment integration
  // A segment "blows up" when max |y| exceeds this along it.
  double blow_up_bound = 1e8;
  // Points per segment in the returned solution, both ends included
  // (junctions are shared, so a phase gets S·(n − 1) + 1 points).
  int output_points_per_segment = 11;
  // After Newton converges, max(|continuity|, |g|) must not exceed this;
  // otherwise the status is kUnverified.
  double residual_tolerance = 1e-8;
  NewtonOptions newton;
  // Checks the options; on failure returns false and says why.
  bool validate(std::string* why) const;
};

struct ShootingSummary {
  Status status = Status::kSolverFailure;
  std::string message;
  int iterations = 0;  // Newton iterations
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  int segments = 0;  // all phases
  int threads = 0;   // threads actually used
  int unknowns = 0;
  // When a segment integration stopped the solve (failed_segment >= 0;
  // otherwise the fields below are −1 / 0 / ""):
  int failed_phase = -1;
  int failed_segment = -1;      // within the phase
  double failed_tau_begin = 0;  // the segment's τ-interval
  double failed_tau_end = 0;
  double failed_tau = 0;        // where the integration stopped
  std::string failure_reason;   // what CVODES / the problem / the bound said
  double boundary_residual = 0.0;  // max |g| at the returned solution
  double matching_residual = 0.0;  // max |φ_{k,j} − s_{k,j+1}| over junctions
  std::int64_t rhs_evaluations = 0;  // Mpbvp::rhs calls (with or without derivatives)
  std::int64_t integration_steps = 0;
  double wall_time_s = 0.0;
  std::string brief_report() const;
  std::string full_report() const;
};

struct ShootingResult {
  // On the fine mesh of CVODES outputs (output_points_per_segment per
  // segment); on failure, the last iterate on the segment starts.
  MpbvpSolution solution;
  ShootingSummary summary;
};

// Solves `problem` from `guess` (any mesh; it is interpolated linearly at
// the segment starts).
ShootingResult solve_shooting(const Mpbvp& problem, const MpbvpSolution& guess,
                              const ShootingOptions& options = {});

// One segment of phase `phase` integrated from y(τ_begin) = y_begin with the
// options' integrator and tolerances, and (if `sensitivities`) the Jacobian
// blocks of the end state: d_start = ∂y(τ_end)/∂y_begin, d_parameters =
// ∂y(τ_end)/∂P. For diagnostics and derivative checks; solve_shooting uses
// the same routine.
struct SegmentIntegration {
  Status status = Status::kSolverFailure;
  std::string message;
  double failure_tau = 0.0;
  Eigen::VectorXd y_end;
  Eigen::MatrixXd d_start;
  Eigen::MatrixXd d_parameters;
  std::int64_t rhs_evaluations = 0;
  std::int64_t steps = 0;
};
SegmentIntegration integrate_segment(const Mpbvp& problem, int phase, double tau_begin,
                                     double tau_end, const Eigen::VectorXd& y_begin,
                                     const Eigen::VectorXd& parameters,
                                     const ShootingOptions& options, bool sensitivities = true);

}  // namespace libopt
