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

StageSystem::StageSystem(const Mpbvp& problem, const LobattoTableau& tableau, std::vector<Eigen::VectorXd> meshes)
    : problem_(problem), tableau_(tableau), meshes_(std::move(meshes)) {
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
  int row = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int d = problem.dimension(k);
    for (Eigen::Index i = 0; i + 1 < meshes_[k].size(); ++i) {
      const int first = static_cast<int>(i) * (s - 1);
      for (int j = 1; j < s; ++j) {
        for (int l = 0; l < s; ++l) structure_.add_block(row + (j - 1) * d, offset_[k] + d * (first + l), d, d);
        if (np > 0) structure_.add_block(row + (j - 1) * d, p_offset_, d, np);
      }
      row += (s - 1) * d;
    }
  }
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
  return collocation::slopes(problem_, layout_, z, F, &rhs_evaluations_, error);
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
  int block_id = 0;  // the blocks in the constructor's order
  // A block the problem leaves empty (no dependence) stays zero.
  auto put = [&](const Eigen::MatrixXd& block) {
    const int id = block_id++;
    if (block.size() == 0) return true;
    Eigen::Map<Eigen::MatrixXd> to = J->block(id);
    if (block.rows() == to.rows() && block.cols() == to.cols()) {
      to = block;
      return true;
    }
    if (error) *error = "a Jacobian block of the problem has the wrong shape";
    return false;
  };
  const int N = problem_.num_phases(), np = problem_.num_parameters(), s = tableau_.stages();
  const Eigen::MatrixXd& a = tableau_.a();
  const Eigen::VectorXd P = z.tail(np);
  R.resize(size_);
  int row = 0;
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  std::vector<Eigen::VectorXd> f(s);
  std::vector<Eigen::MatrixXd> Jy(s), Jp(s);
  Eigen::MatrixXd block;
  for (int k = 0; k < N; ++k) {
    const int d = problem_.dimension(k);
    const Eigen::VectorXd& t = meshes_[k];
    const Eigen::VectorXd& tau = points_[k];
    auto y = [&](Eigen::Index j) { return z.segment(offset_[k] + d * j, d); };
    ya[k] = y(0);
    yb[k] = y(tau.size() - 1);
    ++rhs_evaluations_;
    if (!problem_.rhs(k, tau(0), y(0), P, f[0], jac ? &Jy[0] : nullptr, jac ? &Jp[0] : nullptr, error))
      return false;
    for (Eigen::Index i = 0; i + 1 < t.size(); ++i) {
      const double h = t(i + 1) - t(i);
      const Eigen::Index first = i * (s - 1);
      for (int l = 1; l < s; ++l) {
        ++rhs_evaluations_;
        if (!problem_.rhs(k, tau(first + l), y(first + l), P, f[l], jac ? &Jy[l] : nullptr,
                          jac ? &Jp[l] : nullptr, error))
          return false;
      }
      for (int j = 1; j < s; ++j) {
        Eigen::VectorXd r = y(first + j) - y(first);
        for (int l = 0; l < s; ++l) r -= h * a(j, l) * f[l];
        R.segment(row + (j - 1) * d, d) = r;
        if (!jac) continue;
        for (int l = 0; l < s; ++l) {
          block = -h * a(j, l) * Jy[l];
          if (l == j) block.diagonal().array() += 1.0;
          if (l == 0) block.diagonal().array() -= 1.0;
          if (!put(block)) return false;
        }
        if (np > 0) {
          block = Eigen::MatrixXd::Zero(d, np);
          for (int l = 0; l < s; ++l) block -= h * a(j, l) * Jp[l];
          if (!put(block)) return false;
        }
      }
      row += (s - 1) * d;
      f[0].swap(f[s - 1]);
      if (jac) {
        Jy[0].swap(Jy[s - 1]);
        Jp[0].swap(Jp[s - 1]);
      }
    }
  }
  Eigen::VectorXd g;
  BoundaryJacobian bj;
  if (!problem_.boundary(ya, yb, P, g, jac ? &bj : nullptr, error)) return false;
  R.segment(row, g.size()) = g;
  if (jac) {
    for (int k = 0; k < N; ++k) {
      if (!put(bj.d_start[k]) || !put(bj.d_end[k])) return false;
    }
    if (np > 0 && !put(bj.d_parameters)) return false;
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
