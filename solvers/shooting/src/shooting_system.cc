#include "shooting_system.h"

#include <algorithm>
#include <cstdio>

namespace libopt::shooting {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void add_block(Triplets& t, int row, int col, const Eigen::MatrixXd& block) {
  for (Eigen::Index j = 0; j < block.cols(); ++j)
    for (Eigen::Index i = 0; i < block.rows(); ++i)
      if (block(i, j) != 0.0)
        t.emplace_back(row + static_cast<int>(i), col + static_cast<int>(j), block(i, j));
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::string SegmentFailure::describe() const {
  if (segment < 0) return why;
  return "segment " + std::to_string(segment) + " of phase " + std::to_string(phase) +
         " (tau in [" + num(tau_begin) + ", " + num(tau_end) + "]) failed at tau = " + num(tau) +
         ": " + why;
}

ShootingSystem::ShootingSystem(const Mpbvp& problem, const ShootingOptions& options,
                               SegmentPool& pool)
    : problem_(problem), options_(options), pool_(pool) {
  const int S = options.segments_per_phase;
  int unknown = 0, row = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    first_segment_.push_back(static_cast<int>(segments_.size()));
    continuity_row_.push_back(row);
    for (int j = 0; j < S; ++j) {
      // Breakpoints j/S; the last is exactly 1.
      const double a = static_cast<double>(j) / S;
      const double b = j + 1 == S ? 1.0 : static_cast<double>(j + 1) / S;
      segments_.push_back({k, j, a, b, unknown});
      unknown += d;
    }
    row += d * (S - 1);
  }
  p_offset_ = unknown;
  size_ = unknown + problem.num_parameters();
  boundary_offset_ = row;
}

Eigen::VectorXd ShootingSystem::pack(const MpbvpSolution& guess) const {
  Eigen::VectorXd z(size_);
  for (const Segment& s : segments_)
    z.segment(s.unknown, problem_.dimension(s.phase)) = guess.interpolate(s.phase, s.tau_begin);
  z.tail(problem_.num_parameters()) = guess.parameters;
  return z;
}

bool ShootingSystem::integrate_all(const Eigen::VectorXd& z, bool sensitivities, int outputs,
                                   std::vector<SegmentOutcome>& outcomes, std::string* error) {
  const int n = num_segments();
  const Eigen::VectorXd P = z.tail(problem_.num_parameters());
  std::vector<Eigen::VectorXd> starts(static_cast<size_t>(n));
  for (int g = 0; g < n; ++g)
    starts[g] = z.segment(segments_[g].unknown, problem_.dimension(segments_[g].phase));
  outcomes.assign(static_cast<size_t>(n), SegmentOutcome{});
  pool_.run(n, [&](SUNContext context, int g) {
    const Segment& s = segments_[g];
    SegmentRequest request;
    request.phase = s.phase;
    request.tau_begin = s.tau_begin;
    request.tau_end = s.tau_end;
    request.y_begin = &starts[g];
    request.parameters = &P;
    request.sensitivities = sensitivities;
    request.output_points = outputs;
    outcomes[g] = integrate(context, problem_, request, options_);
  });
  // Everything below runs on this thread, in segment order.
  last_failure_.reset();
  for (const SegmentOutcome& o : outcomes) {
    rhs_evaluations_ += o.rhs_evaluations;
    steps_ += o.steps;
  }
  for (int g = 0; g < n; ++g) {
    const SegmentOutcome& o = outcomes[g];
    if (o.status == Status::kConverged) continue;
    const Segment& s = segments_[g];
    last_failure_ = SegmentFailure{o.status, s.phase, s.index, s.tau_begin, s.tau_end,
                                   o.tau_failure, o.why};
    if (error) *error = last_failure_->describe();
    return false;
  }
  return true;
}

bool ShootingSystem::evaluate(const Eigen::VectorXd& z, bool sensitivities, Eigen::VectorXd& R,
                              Triplets* t, std::string* error) {
  last_was_jacobian_ = sensitivities;
  std::vector<SegmentOutcome> outcomes;
  const int outputs = sensitivities ? 0 : options_.output_points_per_segment;
  if (!integrate_all(z, sensitivities, outputs, outcomes, error)) return false;
  const int N = problem_.num_phases();
  const int np = problem_.num_parameters();
  const Eigen::VectorXd P = z.tail(np);
  R.resize(size_);
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  for (int k = 0; k < N; ++k) {
    const int d = problem_.dimension(k);
    const int first = first_segment_[k];
    const int last = first + options_.segments_per_phase - 1;
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d, d);
    for (int g = first; g < last; ++g) {
      const int row = continuity_row_[k] + d * (g - first);
      R.segment(row, d) = outcomes[g].y_end - z.segment(segments_[g + 1].unknown, d);
      if (t) {
        add_block(*t, row, segments_[g].unknown, outcomes[g].d_start);
        add_block(*t, row, segments_[g + 1].unknown, -I);
        if (np > 0) add_block(*t, row, p_offset_, outcomes[g].d_parameters);
      }
    }
    ya[k] = z.segment(segments_[first].unknown, d);
    yb[k] = outcomes[last].y_end;
  }
  Eigen::VectorXd g;
  BoundaryJacobian bj;
  std::string why;
  if (!problem_.boundary(ya, yb, P, g, t ? &bj : nullptr, &why)) {
    last_failure_ = SegmentFailure{Status::kNanDetected, -1, -1, 0, 0, 0,
                                   "the boundary residual failed: " + why};
    if (error) *error = last_failure_->why;
    return false;
  }
  R.tail(g.size()) = g;
  if (t) {
    Eigen::MatrixXd dP = bj.d_parameters;
    for (int k = 0; k < N; ++k) {
      const int first = first_segment_[k];
      const int last = first + options_.segments_per_phase - 1;
      add_block(*t, boundary_offset_, segments_[first].unknown, bj.d_start[k]);
      add_block(*t, boundary_offset_, segments_[last].unknown, bj.d_end[k] * outcomes[last].d_start);
      if (np > 0) dP += bj.d_end[k] * outcomes[last].d_parameters;
    }
    if (np > 0) add_block(*t, boundary_offset_, p_offset_, dP);
  } else {
    cached_z_ = z;
    cached_outcomes_ = std::move(outcomes);
  }
  return true;
}

bool ShootingSystem::residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) {
  return evaluate(z, false, R, nullptr, error);
}

bool ShootingSystem::jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R,
                              Eigen::SparseMatrix<double>& J, std::string* error) {
  Triplets triplets;
  if (!evaluate(z, true, R, &triplets, error)) return false;
  J.resize(size_, size_);
  J.setFromTriplets(triplets.begin(), triplets.end());
  return true;
}

bool ShootingSystem::solution(const Eigen::VectorXd& z, MpbvpSolution& s, double* matching,
                              double* boundary, std::string* error) {
  if (!(cached_z_.size() == z.size() && cached_z_ == z)) {
    Eigen::VectorXd R;
    if (!evaluate(z, false, R, nullptr, error)) return false;
  }
  const std::vector<SegmentOutcome>& out = cached_outcomes_;
  const int N = problem_.num_phases();
  const int np = problem_.num_parameters();
  const int S = options_.segments_per_phase;
  const int m = options_.output_points_per_segment;
  s.phases.clear();
  s.parameters = z.tail(np);
  *matching = 0.0;
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  for (int k = 0; k < N; ++k) {
    const int d = problem_.dimension(k);
    const int first = first_segment_[k];
    MpbvpPhaseMesh mesh;
    mesh.tau.resize(S * (m - 1) + 1);
    mesh.y.resize(d, S * (m - 1) + 1);
    int col = 0;
    for (int j = 0; j < S; ++j) {
      const SegmentOutcome& o = out[first + j];
      // Each segment's points but its end, which is the next segment's start.
      for (int i = 0; i + 1 < m; ++i, ++col) {
        mesh.tau(col) = o.output_tau(i);
        mesh.y.col(col) = o.output_y.col(i);
      }
      if (j + 1 < S) {
        const double gap = (o.y_end - out[first + j + 1].output_y.col(0)).cwiseAbs().maxCoeff();
        *matching = std::max(*matching, gap);
      }
    }
    const SegmentOutcome& last = out[first + S - 1];
    mesh.tau(col) = 1.0;
    mesh.y.col(col) = last.y_end;
    ya[k] = mesh.y.col(0);
    yb[k] = last.y_end;
    s.phases.push_back(std::move(mesh));
  }
  Eigen::VectorXd g;
  std::string why;
  if (!problem_.boundary(ya, yb, s.parameters, g, nullptr, &why)) {
    if (error) *error = "the boundary residual failed: " + why;
    return false;
  }
  *boundary = g.size() ? g.cwiseAbs().maxCoeff() : 0.0;
  return true;
}

MpbvpSolution ShootingSystem::segment_starts(const Eigen::VectorXd& z) const {
  MpbvpSolution s;
  const int S = options_.segments_per_phase;
  for (int k = 0; k < problem_.num_phases(); ++k) {
    const int d = problem_.dimension(k);
    MpbvpPhaseMesh mesh;
    mesh.tau.resize(S + 1);
    mesh.y.resize(d, S + 1);
    for (int j = 0; j < S; ++j) {
      const Segment& seg = segments_[first_segment_[k] + j];
      mesh.tau(j) = seg.tau_begin;
      mesh.y.col(j) = z.segment(seg.unknown, d);
    }
    mesh.tau(S) = 1.0;
    mesh.y.col(S) = mesh.y.col(S - 1);  // the end is not known without integrating
    s.phases.push_back(std::move(mesh));
  }
  s.parameters = z.tail(problem_.num_parameters());
  return s;
}

std::string ShootingSystem::equation_name(int i) const {
  if (i >= boundary_offset_)
    return "boundary condition: " + problem_.residual_name(i - boundary_offset_);
  for (int k = problem_.num_phases() - 1; k >= 0; --k) {
    if (i < continuity_row_[k]) continue;
    const int d = problem_.dimension(k);
    const int j = (i - continuity_row_[k]) / d;
    const Segment& next = segments_[first_segment_[k] + j + 1];
    return "continuity of " + problem_.component_name(k, (i - continuity_row_[k]) % d) +
           " between segments " + std::to_string(j) + " and " + std::to_string(j + 1) +
           " of phase " + std::to_string(k) + " (tau = " + num(next.tau_begin) + ")";
  }
  return NewtonSystem::equation_name(i);
}

std::string ShootingSystem::unknown_name(int i) const {
  if (i >= p_offset_) return problem_.parameter_name(i - p_offset_);
  for (int g = num_segments() - 1; g >= 0; --g) {
    const Segment& s = segments_[g];
    if (i < s.unknown) continue;
    return problem_.component_name(s.phase, i - s.unknown) + " at the start of segment " +
           std::to_string(s.index) + " of phase " + std::to_string(s.phase);
  }
  return NewtonSystem::unknown_name(i);
}

}  // namespace libopt::shooting
