#include "stage_system.h"

namespace libopt::collocation {

Eigen::VectorXd stage_points(const LobattoTableau& tableau, const Eigen::VectorXd& t) {
  const int s = tableau.stages();
  const Eigen::Index intervals = t.size() - 1;
  Eigen::VectorXd p(intervals * (s - 1) + 1);
  for (Eigen::Index i = 0; i < intervals; ++i)
    for (int l = 0; l < s - 1; ++l) p(i * (s - 1) + l) = t(i) + tableau.nodes()(l) * (t(i + 1) - t(i));
  p(p.size() - 1) = t(intervals);
  return p;
}

StageSystem::StageSystem(const Mpbvp& problem, const LobattoTableau& tableau, std::vector<Eigen::VectorXd> meshes,
                         TaskPool* pool)
    : problem_(problem), tableau_(tableau), meshes_(std::move(meshes)), pool_(pool) {
  const int s = tableau_.stages();
  int off = 0, rows = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    Eigen::VectorXd p = stage_points(tableau_, meshes_[k]);
    offset_.push_back(off);
    off += problem.dimension(k) * static_cast<int>(p.size());
    rows += problem.dimension(k) * static_cast<int>(p.size() - 1);
    points_.push_back(std::move(p));
  }
  p_offset_ = off;
  size_ = off + problem.num_parameters();
  boundary_offset_ = rows;
  layout_ = lay_out(problem, points_);
  f_.resize(static_cast<size_t>(layout_.num_points()));
  f_y_.resize(f_.size());
  f_p_.resize(f_.size());
  // The Jacobian's blocks, in the order evaluate() fills them.
  structure_ = BlockSparseMatrix(size_);
  const int np = problem.num_parameters(), nb = problem.num_boundary_conditions();
  {
    size_t blocks = 0, values = 0;
    for (int k = 0; k < problem.num_phases(); ++k) {
      const size_t d = problem.dimension(k), intervals = meshes_[k].size() - 1;
      blocks += intervals * (s - 1) * (s + (np > 0)) + 2;
      values += intervals * (s - 1) * d * (s * d + np) + 2 * nb * d;
    }
    structure_.reserve(blocks + 1, values + static_cast<size_t>(nb) * np);
  }
  int row = 0, block = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    for (Eigen::Index i = 0; i + 1 < meshes_[k].size(); ++i) {
      intervals_.push_back({k, static_cast<int>(i), row, block});
      const int first = static_cast<int>(i) * (s - 1);
      for (int j = 1; j < s; ++j) {
        for (int l = 0; l < s; ++l) structure_.add_block(row + (j - 1) * d, offset_[k] + d * (first + l), d, d);
        if (np > 0) structure_.add_block(row + (j - 1) * d, p_offset_, d, np);
      }
      row += (s - 1) * d;
      block += (s - 1) * (s + (np > 0));
    }
  }
  boundary_block_ = block;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    structure_.add_block(row, offset_[k], nb, d);
    structure_.add_block(row, offset_[k] + d * static_cast<int>(points_[k].size() - 1), nb, d);
  }
  if (np > 0) structure_.add_block(row, p_offset_, nb, np);
}

Eigen::VectorXd StageSystem::pack(const MpbvpSolution& s) const { return collocation::pack(problem_, layout_, s); }

MpbvpSolution StageSystem::unpack(const Eigen::VectorXd& z) const { return collocation::unpack(problem_, layout_, z); }

bool StageSystem::residual(const Eigen::VectorXd& z, Eigen::VectorXd& R, std::string* error) {
  return evaluate(z, R, nullptr, error);
}

bool StageSystem::jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, Eigen::SparseMatrix<double>& J,
                           std::string* error) {
  BlockSparseMatrix blocks;
  if (!block_jacobian(z, R, blocks, error)) return false;
  J = blocks.to_sparse();
  return true;
}

bool StageSystem::block_jacobian(const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix& J,
                                 std::string* error) {
  if (J.same_structure(structure_))
    J.set_zero();
  else
    J = structure_;
  return evaluate(z, R, &J, error);
}

bool StageSystem::slopes(const Eigen::VectorXd& z, std::vector<Eigen::MatrixXd>& F, std::string* error) {
  return collocation::slopes(problem_, layout_, z, F, &rhs_evaluations_, pool_, error);
}

void StageSystem::polynomial(int k, Eigen::Index i, double theta, const Eigen::VectorXd& z,
                             const std::vector<Eigen::MatrixXd>& F, Eigen::VectorXd* u,
                             Eigen::VectorXd* du) const {
  const int s = tableau_.stages(), d = problem_.dimension(k);
  const double h = meshes_[k](i + 1) - meshes_[k](i);
  const Eigen::Index first = i * (s - 1);
  const auto slopes = F[k].middleCols(first, s);
  if (u) *u = z.segment(offset_[k] + d * first, d) + h * slopes * tableau_.integrated_basis(theta);
  if (du) *du = slopes * tableau_.basis(theta);
}

bool StageSystem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix* J,
                           std::string* error) {
  const bool jac = J != nullptr;
  const int N = problem_.num_phases(), np = problem_.num_parameters();
  const Eigen::VectorXd P = z.tail(np);
  R.resize(size_);
  // Every point's F (each point once: an interval end serves both
  // intervals), then every interval's equations from them.
  auto at_point = [&](int, int q, std::string* why) {
    const int k = layout_.phase_of_point(q);
    const int d = problem_.dimension(k), j = q - layout_.first_point[k];
    return problem_.rhs(k, points_[k](j), z.segment(offset_[k] + d * j, d), P, f_[q], jac ? &f_y_[q] : nullptr,
                        jac ? &f_p_[q] : nullptr, why);
  };
  rhs_evaluations_ += layout_.num_points();
  if (!run_checked(pool_, layout_.num_points(), at_point, error)) return false;
  auto in_interval = [&](int, int g, std::string* why) { return assemble(intervals_[g], z, R, J, why); };
  if (!run_checked(pool_, static_cast<int>(intervals_.size()), in_interval, error)) return false;
  Eigen::VectorXd g;
  BoundaryJacobian bj;
  if (!boundary_at_ends(problem_, layout_, z, g, jac ? &bj : nullptr, error)) return false;
  R.segment(boundary_offset_, g.size()) = g;
  if (!jac) return true;
  int id = boundary_block_;
  auto put = [&](const Eigen::MatrixXd& block) {
    Eigen::Map<Eigen::MatrixXd> to = J->block(id++);
    if (block.size() == 0) return true;  // no dependence: stays zero
    if (block.rows() == to.rows() && block.cols() == to.cols()) {
      to = block;
      return true;
    }
    if (error) *error = "a boundary Jacobian block of the problem has the wrong shape";
    return false;
  };
  for (int k = 0; k < N; ++k)
    if (!put(bj.d_start[k]) || !put(bj.d_end[k])) return false;
  return np == 0 || put(bj.d_parameters);
}

bool StageSystem::assemble(const Interval& in, const Eigen::VectorXd& z, Eigen::VectorXd& R, BlockSparseMatrix* J,
                           std::string* error) const {
  const int k = in.phase, d = problem_.dimension(k), s = tableau_.stages(), np = problem_.num_parameters();
  const Eigen::MatrixXd& a = tableau_.a();
  const double h = meshes_[k](in.index + 1) - meshes_[k](in.index);
  const int first = in.index * (s - 1);     // its first point in the phase
  const int q = layout_.first_point[k] + first;  // and among all points
  auto y = [&](int l) { return z.segment(offset_[k] + d * (first + l), d); };
  auto shape = [&](const Eigen::MatrixXd& m, int cols) {
    if (m.rows() == d && m.cols() == cols) return true;
    *error = "a Jacobian block of the problem has the wrong shape";
    return false;
  };
  int id = in.block;
  for (int j = 1; j < s; ++j) {
    auto r = R.segment(in.row + (j - 1) * d, d);
    r = y(j) - y(0);
    for (int l = 0; l < s; ++l) r -= h * a(j, l) * f_[q + l];
    if (!J) continue;
    for (int l = 0; l < s; ++l) {
      const Eigen::MatrixXd& f_y = f_y_[q + l];
      Eigen::Map<Eigen::MatrixXd> to = J->block(id++);
      if (f_y.size() == 0) {  // no dependence on y
        to.setZero();
      } else {
        if (!shape(f_y, d)) return false;
        to = -h * a(j, l) * f_y;
      }
      if (l == j) to.diagonal().array() += 1.0;
      if (l == 0) to.diagonal().array() -= 1.0;
    }
    if (np > 0) {
      Eigen::Map<Eigen::MatrixXd> to = J->block(id++);
      to.setZero();
      for (int l = 0; l < s; ++l) {
        if (!shape(f_p_[q + l], np)) return false;
        to -= h * a(j, l) * f_p_[q + l];
      }
    }
  }
  return true;
}

std::vector<LocalBlock> StageSystem::local_blocks() const {
  const int s = tableau_.stages();
  std::vector<LocalBlock> out;
  int row = 0;
  for (int k = 0; k < problem_.num_phases(); ++k) {
    const int d = problem_.dimension(k);
    for (Eigen::Index i = 0; i + 1 < meshes_[k].size(); ++i) {
      const int first = static_cast<int>(i) * (s - 1);
      // Unknowns Y_1 … Y_{s-2}, equations j = 1 … s-2 (j = s-1 ties the next node).
      out.push_back({offset_[k] + d * (first + 1), row, d * (s - 2)});
      row += (s - 1) * d;
    }
  }
  return out;
}

std::string StageSystem::equation_name(int i) const {
  if (i >= boundary_offset_) return "boundary condition: " + problem_.residual_name(i - boundary_offset_);
  const int s = tableau_.stages();
  int k, group, comp;
  if (!locate_row(problem_, layout_, i, &k, &group, &comp)) return NewtonSystem::equation_name(i);
  return "collocation, phase " + std::to_string(k) + " interval " + std::to_string(group / (s - 1)) + " stage " +
         std::to_string(group % (s - 1) + 1) + ", " + problem_.component_name(k, comp);
}

std::string StageSystem::unknown_name(int i) const { return point_unknown_name(problem_, layout_, i, "point"); }

}  // namespace libopt::collocation
