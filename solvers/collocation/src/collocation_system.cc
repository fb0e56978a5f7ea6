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

CollocationSystem::CollocationSystem(const Mpbvp& problem, std::vector<Eigen::VectorXd> meshes)
    : problem_(problem), meshes_(std::move(meshes)) {
  int off = 0, rows = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    offset_.push_back(off);
    const int M = static_cast<int>(meshes_[k].size());
    off += problem.dimension(k) * M;
    rows += problem.dimension(k) * (M - 1);
  }
  p_offset_ = off;
  size_ = off + problem.num_parameters();
  boundary_offset_ = rows;
  layout_ = lay_out(problem, meshes_);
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
  return slopes(problem_, layout_, z, F, &rhs_evaluations_, error);
}

bool CollocationSystem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& R, Triplets* t,
                                 std::string* error) {
  const int N = problem_.num_phases();
  const int np = problem_.num_parameters();
  const Eigen::VectorXd P = z.tail(np);
  R.resize(size_);
  const bool jac = t != nullptr;
  int row = 0;
  std::vector<Eigen::VectorXd> ya(N), yb(N);
  Eigen::VectorXd fa, fb, fm, ym;
  Eigen::MatrixXd Ja, Jb, Jm, Pa, Pb, Pm;
  for (int k = 0; k < N; ++k) {
    const int d = problem_.dimension(k);
    const Eigen::VectorXd& tau = meshes_[k];
    const Eigen::Index M = tau.size();
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d, d);
    auto y = [&](Eigen::Index j) { return z.segment(offset_[k] + d * j, d); };
    ya[k] = y(0);
    yb[k] = y(M - 1);
    ++rhs_evaluations_;
    if (!problem_.rhs(k, tau(0), y(0), P, fa, jac ? &Ja : nullptr, jac ? &Pa : nullptr, error))
      return false;
    for (Eigen::Index i = 0; i + 1 < M; ++i) {
      const double h = tau(i + 1) - tau(i);
      rhs_evaluations_ += 2;
      if (!problem_.rhs(k, tau(i + 1), y(i + 1), P, fb, jac ? &Jb : nullptr, jac ? &Pb : nullptr,
                        error))
        return false;
      ym = 0.5 * (y(i) + y(i + 1)) - h / 8.0 * (fb - fa);
      if (!problem_.rhs(k, tau(i) + 0.5 * h, ym, P, fm, jac ? &Jm : nullptr, jac ? &Pm : nullptr,
                        error))
        return false;
      R.segment(row, d) = y(i + 1) - y(i) - h / 6.0 * (fa + 4.0 * fm + fb);
      if (jac) {
        const Eigen::MatrixXd dym_da = 0.5 * I + h / 8.0 * Ja;
        const Eigen::MatrixXd dym_db = 0.5 * I - h / 8.0 * Jb;
        add_block(*t, row, offset_[k] + d * i, -I - h / 6.0 * (Ja + 4.0 * Jm * dym_da));
        add_block(*t, row, offset_[k] + d * (i + 1), I - h / 6.0 * (Jb + 4.0 * Jm * dym_db));
        if (np > 0) {
          const Eigen::MatrixXd dym_dp = -h / 8.0 * (Pb - Pa);
          add_block(*t, row, p_offset_, -h / 6.0 * (Pa + 4.0 * (Pm + Jm * dym_dp) + Pb));
        }
      }
      row += d;
      fa.swap(fb);
      if (jac) {
        Ja.swap(Jb);
        Pa.swap(Pb);
      }
    }
  }
  // Boundary rows.
  Eigen::VectorXd g;
  BoundaryJacobian bj;
  if (!problem_.boundary(ya, yb, P, g, jac ? &bj : nullptr, error)) return false;
  R.segment(row, g.size()) = g;
  if (jac) {
    for (int k = 0; k < N; ++k) {
      const int d = problem_.dimension(k);
      const Eigen::Index M = meshes_[k].size();
      add_block(*t, row, offset_[k], bj.d_start[k]);
      add_block(*t, row, offset_[k] + d * (M - 1), bj.d_end[k]);
    }
    if (np > 0) add_block(*t, row, p_offset_, bj.d_parameters);
  }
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
