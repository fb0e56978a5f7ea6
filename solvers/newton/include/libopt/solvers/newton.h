#pragma once
// Damped Newton method for F(z) = 0 with a sparse Jacobian (Deuflhard's
// error-oriented damping, NLEQ-ERR: a step is accepted when the simplified
// correction J⁻¹F(z + λΔ) is smaller than the Newton correction Δ, which
// is invariant under scaling of the equations; the damping λ is predicted
// from the last step's contraction and corrected from each trial's
// linearisation error, both in the RMS of the scaled corrections, so that
// a short step is lengthened as soon as the problem allows). After a full
// step whose simplified correction is under a tenth of Δ, up to four more
// simplified (chord) steps reuse the factorisation, each while it
// contracts by 10 at least: near the root a residual then does a
// Jacobian's work.
// Converged when a simplified correction after a full step (or the
// Newton correction itself) is below the tolerance.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "libopt/logging.h"
#include "libopt/solvers/block_sparse_matrix.h"
#include "libopt/solvers/condensed_lu.h"
#include "libopt/solvers/sparse_lu.h"
#include "libopt/status.h"

namespace libopt {

class NewtonSystem {
 public:
  virtual ~NewtonSystem() = default;
  virtual int size() const = 0;
  // F(z); false with a message when it cannot be evaluated.
  virtual bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& F, std::string* error) = 0;
  // F(z) and its Jacobian (same sparsity pattern at every call is best).
  virtual bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F,
                        Eigen::SparseMatrix<double>& J, std::string* error) = 0;
  // Groups of unknowns that only their own equations and the coupled ones
  // involve (see condensed_lu.h): Newton then eliminates them block by
  // block before the sparse factorisation, from the Jacobian as dense
  // blocks (block_jacobian, which such a system must give). Empty:
  // factorise J as it is.
  virtual std::vector<LocalBlock> local_blocks() const { return {}; }
  // F(z) and its Jacobian as dense blocks, each block entirely inside one
  // local block's equations (unknowns) or outside all; the same blocks at
  // every call are best (a new structure is analysed again).
  virtual bool block_jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& F, BlockSparseMatrix& J,
                              std::string* error) {
    (void)z, (void)F, (void)J;
    if (error) *error = "the system declares local blocks but gives no block Jacobian";
    return false;
  }
  // Names for diagnostics.
  virtual std::string equation_name(int i) const { return "F[" + std::to_string(i) + "]"; }
  virtual std::string unknown_name(int i) const { return "z[" + std::to_string(i) + "]"; }
};

struct NewtonOptions {
  int max_iterations = 60;
  // Converged when the full-step Newton correction satisfies
  // max_i |Δ_i| / (1 + |z_i|) <= tolerance.
  double tolerance = 1e-10;
  double min_damping = 1e-8;
  // Evaluate F once more at the converged point for residual_norm. Callers
  // that evaluate it themselves afterwards (collocation) switch it off;
  // residual_norm is then max |F| at the last point evaluated before the
  // final correction.
  bool final_residual = true;
  // KLU: about 20 % faster than UMFPACK on the block-banded collocation
  // and shooting systems (VLS: 0.19 -> 0.15 s CPU for the whole solve).
  SparseLuBackend linear_solver = SparseLuBackend::kKlu;
  LogCallback log;
};

struct NewtonSummary {
  Status status = Status::kSolverFailure;
  std::string message;
  int iterations = 0;
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  double residual_norm = 0.0;    // max |F| at the end (see NewtonOptions::final_residual)
  double correction_norm = 0.0;  // last scaled Newton correction
  int worst_equation = -1;       // index of max |F|
};

// Solves F(z) = 0 starting from z (overwritten by the last iterate). With
// a pool, the condensation of the local blocks runs on its threads (the
// iterates are the same, bit for bit, for any thread count); the system
// evaluates on whatever threads it was given.
NewtonSummary solve_newton(NewtonSystem& system, Eigen::VectorXd& z, const NewtonOptions& options,
                           TaskPool* pool = nullptr);

}  // namespace libopt
