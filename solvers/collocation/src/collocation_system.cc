#include "collocation_system.h"

namespace libopt::collocation {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void add_block(Triplets& t, int row, int col, const Eigen::MatrixXd& block) {
  for (Eigen::Index j = 0; j < block.cols(); ++j)
    for (Eigen::Index i = 0; i < block.rows(); ++i)
      if (block(i, j) != 0.0) t.emplace_back(row + i, col + j, block(i, j));
}

}  // namespace

CollocationSystem::CollocationSystem(const Mpbvp& problem, std::vector<Eigen::VectorXd> meshes, TaskPool* pool)
    : problem_(problem), meshes_(std::move(meshes)), pool_(pool) {
  int off = 0, rows = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    offset_.push_back(off);
    const int M = static_cast<int>(meshes_[k].size());
    for (Eigen::Index i = 0; i + 1 < M; ++i) interval_row_.push_back(rows + problem.dimension(k) * static_cast<int>(i));
    off += problem.dimension(k) * M;
    rows += problem.dimension(k) * (M - 1);
  }
  p_offset_ = off;
  size_ = off + problem.num_parameters();
  boundary_offset_ = rows;
  layout_ = lay_out(problem, meshes_);
  intervals_ = intervals_of(meshes_);
  nodes_.resize(static_cast<size_t>(layout_.num_points()));
  rows_.resize(intervals_.size());
}

Eigen::VectorXd CollocationSystem::pack(const MpbvpSolution& s) const { return collocation::pack(problem_, layout_, s); }

MpbvpSolution CollocationSystem::unpack(const Eigen::VectorXd& z) const {
  return collocation::unpack(problem_, layout_, z);
}

bool CollocationSystem::residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) {
  return evaluate(z, R, nullptr, error);
}

bool CollocationSystem::jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R,
                                 Eigen::SparseMatrix<double>& J, std::string* error) {
  triplets_.clear();
  if (!evaluate(z, R, &triplets_, error)) return false;
  J.resize(size_, size_);
  J.setFromTriplets(triplets_.begin(), triplets_.end());
  return true;
}

bool CollocationSystem::node_slopes(const Eigen::VectorXd& z, std::vector<Eigen::MatrixXd>& F,
                                    std::string* error) {
  return slopes(problem_, layout_, z, F, &rhs_evaluations_, pool_, error);
}

bool CollocationSystem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& R, Triplets* t,
                                 std::string* error) {
  const int N = problem_.num_phases();
  const int np = problem_.num_parameters();
  const Eigen::VectorXd P = z.tail(np);
  R.resize(size_);
  const bool jac = t != nullptr;
  // Every node's F, then every interval's midpoint and rows from them.
  auto at_node = [&](int, int q, std::string* why) {
    const int k = layout_.phase_of_point(q);
    const int d = problem_.dimension(k), j = q - layout_.first_point[k];
    PointRhs& n = nodes_[static_cast<size_t>(q)];
    return problem_.rhs(k, meshes_[k](j), z.segment(offset_[k] + d * j, d), P, n.f, jac ? &n.f_y : nullptr,
                        jac ? &n.f_p : nullptr, why);
  };
  rhs_evaluations_ += layout_.num_points() + static_cast<int>(intervals_.size());
  if (!run_checked(pool_, layout_.num_points(), at_node, error)) return false;
  auto in_interval = [&](int, int g, std::string* why) {
    const auto [k, i] = intervals_[static_cast<size_t>(g)];
    return interval_rows(k, i, g, z, P, jac, R, why);
  };
  if (!run_checked(pool_, static_cast<int>(intervals_.size()), in_interval, error)) return false;
  if (jac) {
    for (size_t g = 0; g < intervals_.size(); ++g) {
      const auto [k, i] = intervals_[g];
      const int d = problem_.dimension(k), row = interval_row_[g];
      add_block(*t, row, offset_[k] + d * static_cast<int>(i), rows_[g].start);
      add_block(*t, row, offset_[k] + d * static_cast<int>(i + 1), rows_[g].end);
      if (np > 0) add_block(*t, row, p_offset_, rows_[g].parameters);
    }
  }
  // Boundary rows.
  Eigen::VectorXd g;
  BoundaryJacobian bj;
  if (!boundary_at_ends(problem_, layout_, z, g, jac ? &bj : nullptr, error)) return false;
  R.segment(boundary_offset_, g.size()) = g;
  if (jac) {
    for (int k = 0; k < N; ++k) {
      const int d = problem_.dimension(k);
      const Eigen::Index M = meshes_[k].size();
      add_block(*t, boundary_offset_, offset_[k], bj.d_start[k]);
      add_block(*t, boundary_offset_, offset_[k] + d * (M - 1), bj.d_end[k]);
    }
    if (np > 0) add_block(*t, boundary_offset_, p_offset_, bj.d_parameters);
  }
  return true;
}

bool CollocationSystem::interval_rows(int k, Eigen::Index i, int g, const Eigen::VectorXd& z,
                                      const Eigen::VectorXd& P, bool jac, Eigen::VectorXd& R, std::string* error) {
  const int d = problem_.dimension(k), np = problem_.num_parameters();
  const Eigen::VectorXd& tau = meshes_[k];
  const double h = tau(i + 1) - tau(i);
  auto y = [&](Eigen::Index j) { return z.segment(offset_[k] + d * j, d); };
  const PointRhs& a = nodes_[static_cast<size_t>(layout_.first_point[k] + i)];
  const PointRhs& b = nodes_[static_cast<size_t>(layout_.first_point[k] + i + 1)];
  IntervalRows& out = rows_[static_cast<size_t>(g)];
  PointRhs& m = out.mid;
  out.y_mid = 0.5 * (y(i) + y(i + 1)) - h / 8.0 * (b.f - a.f);
  if (!problem_.rhs(k, tau(i) + 0.5 * h, out.y_mid, P, m.f, jac ? &m.f_y : nullptr, jac ? &m.f_p : nullptr,
                    error))
    return false;
  R.segment(interval_row_[static_cast<size_t>(g)], d) = y(i + 1) - y(i) - h / 6.0 * (a.f + 4.0 * m.f + b.f);
  if (!jac) return true;
  const auto I = Eigen::MatrixXd::Identity(d, d);
  out.start = -I - h / 6.0 * (a.f_y + 4.0 * m.f_y * (0.5 * I + h / 8.0 * a.f_y));
  out.end = I - h / 6.0 * (b.f_y + 4.0 * m.f_y * (0.5 * I - h / 8.0 * b.f_y));
  if (np > 0) out.parameters = -h / 6.0 * (a.f_p + 4.0 * (m.f_p + m.f_y * (-h / 8.0 * (b.f_p - a.f_p))) + b.f_p);
  return true;
}

std::string CollocationSystem::equation_name(int i) const {
  if (i >= boundary_offset_) return "boundary condition: " + problem_.residual_name(i - boundary_offset_);
  int k, interval, comp;
  if (!locate_row(problem_, layout_, i, &k, &interval, &comp)) return NewtonSystem::equation_name(i);
  return "collocation, phase " + std::to_string(k) + " interval " + std::to_string(interval) + ", " +
         problem_.component_name(k, comp);
}

std::string CollocationSystem::unknown_name(int i) const { return point_unknown_name(problem_, layout_, i, "node"); }

}  // namespace libopt::collocation
