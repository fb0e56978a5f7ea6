#pragma once
// The multiple-shooting equations of an MPBVP as a NewtonSystem.
// Unknowns z = [s_{0,0}, …, s_{0,S−1}, s_{1,0}, …, P] (segment start
// states, phase by phase, then the parameters); equations = [continuity
// φ_{k,j} − s_{k,j+1} for every junction of every phase, then g].

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/solvers/shooting.h"
#include "segment_integrator.h"
#include "segment_pool.h"

namespace libopt::shooting {

struct SegmentFailure {
  Status status = Status::kSolverFailure;
  int phase = -1, segment = -1;  // −1: not a segment (the boundary residual)
  double tau_begin = 0, tau_end = 0, tau = 0;
  std::string why;
  std::string describe() const;
};

class ShootingSystem final : public NewtonSystem {
 public:
  ShootingSystem(const Mpbvp& problem, const ShootingOptions& options, SegmentPool& pool);
  int size() const override { return size_; }
  bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) override;
  bool jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, Eigen::SparseMatrix<double>& J,
                std::string* error) override;
  std::string equation_name(int i) const override;
  std::string unknown_name(int i) const override;

  int num_segments() const { return static_cast<int>(segments_.size()); }
  Eigen::VectorXd pack(const MpbvpSolution& guess) const;
  // The solution on the fine output mesh, and the residual norms, at z.
  bool solution(const Eigen::VectorXd& z, MpbvpSolution& s, double* matching, double* boundary,
                std::string* error);
  // The iterate on the segment starts (for a failed solve).
  MpbvpSolution segment_starts(const Eigen::VectorXd& z) const;

  // The failure of the last evaluation, if it failed; and whether that
  // evaluation was a Jacobian evaluation.
  const std::optional<SegmentFailure>& last_failure() const { return last_failure_; }
  bool last_evaluation_was_jacobian() const { return last_was_jacobian_; }
  std::int64_t rhs_evaluations() const { return rhs_evaluations_; }
  std::int64_t integration_steps() const { return steps_; }

 private:
  struct Segment {
    int phase, index;  // index within the phase
    double tau_begin, tau_end;
    int unknown;  // first unknown of its start state
  };
  bool evaluate(const Eigen::VectorXd& z, bool sensitivities, Eigen::VectorXd& R,
                std::vector<Eigen::Triplet<double>>* triplets, std::string* error);
  bool integrate_all(const Eigen::VectorXd& z, bool sensitivities, int outputs,
                     std::vector<SegmentOutcome>& outcomes, std::string* error);

  const Mpbvp& problem_;
  const ShootingOptions& options_;
  SegmentPool& pool_;
  std::vector<Segment> segments_;
  std::vector<int> first_segment_;  // per phase, index into segments_
  std::vector<int> continuity_row_;  // per phase, first continuity row
  int p_offset_ = 0, boundary_offset_ = 0, size_ = 0;
  std::optional<SegmentFailure> last_failure_;
  bool last_was_jacobian_ = false;
  std::int64_t rhs_evaluations_ = 0, steps_ = 0;
  // The last residual evaluation (with output points), reused by solution().
  Eigen::VectorXd cached_z_;
  std::vector<SegmentOutcome> cached_outcomes_;
};

}  // namespace libopt::shooting
