#include "libopt/solvers/newton.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace libopt {
namespace {

// Chord steps after a full Newton step: at most this many, each while the
// simplified correction falls to at most this fraction of the last one.
constexpr int kChordSteps = 4;
constexpr double kChordContraction = 0.1;
// The predicted damping has stalled after this many consecutive steps
// damped below kShortStep: near a singular Jacobian the prediction can
// keep the steps at a few thousandths for the whole budget (the orbit
// transfer from a 6-point guess by the five-stage formula: 60 iterations,
// not converged), where halving on failure and doubling per iteration
// lengthens them again; the solve goes on by that rule (22 iterations).
constexpr double kShortStep = 0.05;
constexpr int kStalledSteps = 3;

// The convergence test's norm (NewtonOptions::tolerance).
double scaled_norm(const Eigen::VectorXd& d, const Eigen::VectorXd& z) {
  return (d.array().abs() / (1.0 + z.array().abs())).maxCoeff();
}

// The damping strategy's norm: the root mean square of the same scaled
// components, as NLEQ-ERR's scaled Euclidean norm. Its estimates of the
// nonlinearity average over the unknowns; in the maximum norm one strongly
// nonlinear component (a costate at a coarse interval) dictates every
// step, and the steps stay short for many iterations.
double rms_norm(const Eigen::VectorXd& d, const Eigen::VectorXd& z) {
  return std::sqrt((d.array() / (1.0 + z.array().abs())).square().mean());
}

// Deuflhard's estimate of the damping that keeps the Newton path's
// linearisation error at half the step: ½ |Δ| λ² / |Δ̄ − (1 − λ) Δ| for the
// correction Δ, the damping λ tried and the simplified correction Δ̄ there
// (NLEQ-ERR's μ'); 1 when the trial point is where the linear model said.
double damping_estimate(const Eigen::VectorXd& dz, const Eigen::VectorXd& simplified, double damping,
                        const Eigen::VectorXd& z) {
  const double deviation = rms_norm(simplified - (1.0 - damping) * dz, z);
  return deviation > 0.0 ? 0.5 * rms_norm(dz, z) * damping * damping / deviation : 1.0;
}

// F and J at z, and J's factorisation: sparse LU of the system's sparse
// Jacobian, or, for a system with local blocks, its block Jacobian with
// those blocks condensed (a changed structure is analysed again there).
class Linearisation {
 public:
  Linearisation(const NewtonSystem& system, SparseLuBackend backend, TaskPool* pool)
      : sparse_(backend), pool_(pool) {
    std::vector<LocalBlock> blocks = system.local_blocks();
    if (!blocks.empty()) condensed_ = std::make_unique<CondensedLu>(std::move(blocks), backend);
  }
  bool evaluate(NewtonSystem& system, const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string* error) {
    return condensed_ ? system.block_jacobian(z, F, blocks_, error) : system.jacobian(z, F, J_, error);
  }
  bool factorize() {
    if (condensed_) return condensed_->factorize(blocks_, pool_);
    J_.makeCompressed();
    // Symbolic analysis only when the sparsity pattern changed (compared in
    // place: a copy per step would allocate and free megabytes on fine meshes).
    const bool same_pattern =
        pattern_outer_.size() == static_cast<size_t>(J_.outerSize() + 1) &&
        pattern_inner_.size() == static_cast<size_t>(J_.nonZeros()) &&
        std::equal(pattern_outer_.begin(), pattern_outer_.end(), J_.outerIndexPtr()) &&
        std::equal(pattern_inner_.begin(), pattern_inner_.end(), J_.innerIndexPtr());
    if (!same_pattern) {
      sparse_.analyze(J_);
      pattern_outer_.assign(J_.outerIndexPtr(), J_.outerIndexPtr() + J_.outerSize() + 1);
      pattern_inner_.assign(J_.innerIndexPtr(), J_.innerIndexPtr() + J_.nonZeros());
    }
    return sparse_.factorize(J_);
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return condensed_ ? condensed_->solve(b, pool_) : sparse_.solve(b); }
  const std::string& message() const { return condensed_ ? condensed_->message() : sparse_.message(); }

 private:
  SparseLu sparse_;
  Eigen::SparseMatrix<double> J_;
  std::vector<int> pattern_outer_, pattern_inner_;
  std::unique_ptr<CondensedLu> condensed_;
  BlockSparseMatrix blocks_;
  TaskPool* pool_;  // for the condensation; may be null
};

std::string format(const char* fmt, double a, double b, double c) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c);
  return buffer;
}

}  // namespace

NewtonSummary solve_newton(NewtonSystem& system, Eigen::VectorXd& z, const NewtonOptions& options,
                           TaskPool* pool) {
  NewtonSummary s;
  const int n = system.size();
  if (z.size() != n) {
    s.status = Status::kInvalidInput;
    s.message = "start vector has " + std::to_string(z.size()) + " entries for " +
                std::to_string(n) + " unknowns";
    return s;
  }
  if (!z.allFinite()) {
    s.status = Status::kNanDetected;
    s.message = "start vector contains NaN or Inf";
    return s;
  }
  Linearisation lu(system, options.linear_solver, pool);
  Eigen::VectorXd F, F_trial;
  std::string error;
  double damping = 1.0;
  // The last accepted damped step, for the next damping's prediction: its
  // correction, the simplified correction at the point it reached, and the
  // damping (none after a full step's chord steps).
  bool have_last = false;
  double last_norm = 0.0, last_damping = 1.0;
  int short_steps = 0;     // consecutive accepted steps damped below kShortStep
  bool predicting = true;  // false once the prediction has stalled
  Eigen::VectorXd last_bar;
  for (int it = 0; it < options.max_iterations; ++it) {
    s.iterations = it + 1;
    ++s.jacobian_evaluations;
    if (!lu.evaluate(system, z, F, &error)) {
      s.status = error.find("NaN") != std::string::npos ? Status::kNanDetected
                                                         : Status::kEvaluationFailure;
      s.message = "iteration " + std::to_string(it) + ": " + error;
      return s;
    }
    Eigen::Index worst;
    s.residual_norm = F.cwiseAbs().maxCoeff(&worst);
    s.worst_equation = static_cast<int>(worst);
    if (!F.allFinite()) {
      s.status = Status::kNanDetected;
      s.message = "residual is NaN/Inf in " + system.equation_name(s.worst_equation);
      return s;
    }
    if (!lu.factorize()) {
      s.status = Status::kSingularJacobian;
      s.message = "Jacobian " + lu.message() + " at iteration " + std::to_string(it) +
                  " (largest residual in " + system.equation_name(s.worst_equation) + ")";
      return s;
    }
    const Eigen::VectorXd dz = lu.solve(-F);
    if (!dz.allFinite()) {
      s.status = Status::kSingularJacobian;
      s.message = "Newton correction is NaN/Inf at iteration " + std::to_string(it);
      return s;
    }
    const double norm_dz = scaled_norm(dz, z);
    s.correction_norm = norm_dz;
    log_if(options.log, LogLevel::kDebug,
           format("newton %3.0f  |F| %.3e  |dz| %.3e", it, s.residual_norm, norm_dz));
    // Converged: take the last correction and report the residual there.
    auto converge = [&](const Eigen::VectorXd& last) {
      z += last;
      if (options.final_residual) ++s.residual_evaluations;
      if (options.final_residual && system.residual(z, F, &error) && F.allFinite()) {
        Eigen::Index w;
        s.residual_norm = F.cwiseAbs().maxCoeff(&w);
        s.worst_equation = static_cast<int>(w);
      }
      s.status = Status::kConverged;
      s.message = "converged";
      return s;
    };
    if (norm_dz <= options.tolerance) return converge(dz);
    // Damping, Deuflhard's error-oriented strategy (NLEQ-ERR; Deuflhard,
    // Newton Methods for Nonlinear Problems, 2004, sec. 3.3): predicted
    // from the last step's contraction,
    //   λ = min(1, |Δ_{k−1}| |Δ̄_k| / (|Δ̄_k − Δ_k| |Δ_k|) λ_{k−1}),
    // then each trial accepted by the restricted monotonicity test
    // |Δ̄| ≤ (1 − λ/4) |Δ|, corrected to min(λ/2, μ') when it fails and
    // raised to min(1, μ') (tried once) when μ' shows a step four times
    // longer safe. The test and the estimates in the RMS norm. Once the
    // prediction stalls (kStalledSteps), halved on failure and doubled per
    // iteration instead.
    const double rms_dz = rms_norm(dz, z);
    if (have_last && predicting) {
      const double deviation = rms_norm(last_bar - dz, z) * rms_dz;
      damping = deviation > 0.0 ? std::min(1.0, last_norm * rms_norm(last_bar, z) / deviation * last_damping) : 1.0;
      damping = std::max(damping, options.min_damping);
    } else {
      damping = std::min(1.0, 2.0 * damping);
    }
    bool accepted = false;
    bool may_raise = true;           // no trial of this iteration failed or was raised
    double accepted_damping = 0.0;   // passed the test before a raised trial
    Eigen::VectorXd kept_F, kept_simplified;  // its residual and simplified correction
    bool restore = false;                      // back to that trial
    while (damping >= options.min_damping) {
      const Eigen::VectorXd z_trial = z + damping * dz;
      Eigen::VectorXd simplified;
      bool evaluated = true;
      if (restore) {
        F_trial.swap(kept_F);
        simplified.swap(kept_simplified);
        restore = false;
      } else {
        ++s.residual_evaluations;
        evaluated = system.residual(z_trial, F_trial, &error) && F_trial.allFinite();
        if (evaluated) simplified = lu.solve(-F_trial);
      }
      if (evaluated) {
        const double norm_bar = scaled_norm(simplified, z);
        if (rms_norm(simplified, z) <= (1.0 - damping / 4.0) * rms_dz || norm_bar <= options.tolerance) {
          if (predicting && damping < 1.0 && may_raise) {
            const double raised = std::min(1.0, damping_estimate(dz, simplified, damping, z));
            if (raised >= 4.0 * damping) {
              accepted_damping = damping;
              kept_F = F_trial;
              kept_simplified = simplified;
              damping = raised;
              may_raise = false;
              continue;
            }
          }
          short_steps = damping < kShortStep ? short_steps + 1 : 0;
          if (short_steps >= kStalledSteps) predicting = false;
          have_last = true;
          last_norm = rms_dz;
          last_damping = damping;
          last_bar = simplified;
          z = z_trial;
          // After a full step the simplified correction is the next Newton
          // correction to first order (NLEQ-ERR's test): when it is below
          // the tolerance, the iteration has converged without the cost of
          // another Jacobian.
          if (damping == 1.0) {
            // Where the iteration contracts fast (the simplified correction
            // a small fraction of the full one), further simplified steps on
            // the same factorisation converge at that rate for the price of
            // a residual each, not a Jacobian (NLEQ-ERR's chord steps).
            Eigen::VectorXd bar = simplified;
            double nb = norm_bar, previous = norm_dz;
            for (int chord = 0; nb > options.tolerance && chord < kChordSteps &&
                                nb <= kChordContraction * previous;
                 ++chord) {
              const Eigen::VectorXd z_chord = z + bar;
              ++s.residual_evaluations;
              if (!system.residual(z_chord, F_trial, &error) || !F_trial.allFinite()) break;
              Eigen::VectorXd next = lu.solve(-F_trial);
              const double nn = scaled_norm(next, z_chord);
              if (!(nn <= kChordContraction * nb)) break;  // not contracting: a new Jacobian at z
              z = z_chord;
              have_last = false;  // the next correction starts from a full step
              previous = nb;
              nb = nn;
              bar = std::move(next);
            }
            if (nb <= options.tolerance) {
              s.correction_norm = nb;
              Eigen::Index w;
              s.residual_norm = F_trial.cwiseAbs().maxCoeff(&w);
              s.worst_equation = static_cast<int>(w);
              return converge(bar);
            }
          }
          accepted = true;
          break;
        }
      }
      if (accepted_damping > 0.0) {  // the raised trial failed: back to the one that passed
        damping = accepted_damping;
        accepted_damping = 0.0;
        restore = true;
        continue;
      }
      may_raise = false;
      damping = evaluated && predicting ? std::min(0.5 * damping, damping_estimate(dz, simplified, damping, z)) : 0.5 * damping;
    }
    if (!accepted) {
      s.status = Status::kLineSearchFailure;
      s.message = "no damped Newton step reduces the correction (damping below " +
                  format("%.1e", options.min_damping, 0, 0) + ") at iteration " +
                  std::to_string(it) + "; largest residual in " +
                  system.equation_name(s.worst_equation) + ": the guess is too far";
      return s;
    }
  }
  s.status = Status::kMaxIterations;
  s.message = "no convergence in " + std::to_string(options.max_iterations) +
              " Newton iterations (last correction " + format("%.3e", s.correction_norm, 0, 0) + ")";
  return s;
}

}  // namespace libopt
