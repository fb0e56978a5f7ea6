#include <algorithm>

#include "collocation_system.h"
#include "hermite.h"
#include "mesh_pass.h"

namespace libopt::collocation {
namespace {

// Interior points of the five-point Lobatto rule on [0, 1]: the defect of
// the interpolant vanishes at the ends and the midpoint by construction.
constexpr double kLobattoInner = 0.32732683535398857;  // sqrt(21)/14

// Relative defect |S' − F(τ, S)| / (1 + |F|) per interval, max over the
// two interior Lobatto points and the components.
bool estimate_residuals(const Mpbvp& problem, const MpbvpSolution& s,
                        const std::vector<Eigen::MatrixXd>& F, MeshResiduals& out,
                        int* rhs_evaluations, std::string* error) {
  out.interval.resize(problem.num_phases());
  out.max = 0.0;
  Eigen::VectorXd f;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const auto& tau = s.phases[k].tau;
    const Eigen::Index M = tau.size();
    out.interval[k].resize(M - 1);
    for (Eigen::Index i = 0; i + 1 < M; ++i) {
      const Eigen::VectorXd ya = s.phases[k].y.col(i), yb = s.phases[k].y.col(i + 1);
      const Eigen::VectorXd fa = F[k].col(i), fb = F[k].col(i + 1);
      const HermiteInterval cubic{ya, yb, fa, fb, tau(i + 1) - tau(i)};
      double r = 0.0;
      for (double sgn : {-1.0, 1.0}) {
        const double sp = 0.5 + sgn * kLobattoInner;
        ++*rhs_evaluations;
        if (!problem.rhs(k, tau(i) + sp * cubic.h, cubic.value(sp), s.parameters, f, nullptr,
                         nullptr, error))
          return false;
        const Eigen::ArrayXd defect = (cubic.slope(sp) - f).array().abs() / (1.0 + f.array().abs());
        r = std::max(r, defect.maxCoeff());
      }
      out.interval[k](i) = r;
      out.max = std::max(out.max, r);
    }
  }
  return true;
}

// New meshes: intervals over tolerance split in two, or three when far
// over. (Predicting the parts from the residual's h³ rate saves a pass or
// two on smooth problems, but overshoots into the round-off floor of the
// residual on stiff ones such as the long-horizon LQ problem.)
std::vector<Eigen::VectorXd> refine_simpson(const MpbvpSolution& s, const MeshResiduals& res, double tol) {
  std::vector<Eigen::VectorXd> meshes;
  for (size_t k = 0; k < s.phases.size(); ++k) {
    const auto& tau = s.phases[k].tau;
    std::vector<double> t{tau(0)};
    for (Eigen::Index i = 0; i + 1 < tau.size(); ++i) {
      const double h = tau(i + 1) - tau(i);
      const double r = res.interval[k](i);
      const int parts = r > 100.0 * tol ? 3 : r > tol ? 2 : 1;
      for (int p = 1; p < parts; ++p) t.push_back(tau(i) + h * p / parts);
      t.push_back(tau(i + 1));
    }
    meshes.push_back(Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size())));
  }
  return meshes;
}

// The solution on a new mesh, by the C¹ cubic interpolant of the old one.
MpbvpSolution interpolate(const MpbvpSolution& s, const std::vector<Eigen::MatrixXd>& F,
                          const std::vector<Eigen::VectorXd>& meshes) {
  MpbvpSolution out;
  out.parameters = s.parameters;
  for (size_t k = 0; k < s.phases.size(); ++k) {
    const auto& tau = s.phases[k].tau;
    MpbvpPhaseMesh m;
    m.tau = meshes[k];
    m.y.resize(s.phases[k].y.rows(), m.tau.size());
    Eigen::Index i = 0;
    for (Eigen::Index j = 0; j < m.tau.size(); ++j) {
      while (i + 2 < tau.size() && m.tau(j) > tau(i + 1)) ++i;
      const Eigen::VectorXd ya = s.phases[k].y.col(i), yb = s.phases[k].y.col(i + 1);
      const Eigen::VectorXd fa = F[k].col(i), fb = F[k].col(i + 1);
      const HermiteInterval cubic{ya, yb, fa, fb, tau(i + 1) - tau(i)};
      m.y.col(j) = cubic.value((m.tau(j) - tau(i)) / cubic.h);
    }
    out.phases.push_back(std::move(m));
  }
  return out;
}
int count_points(const std::vector<Eigen::VectorXd>& meshes) {
  int n = 0;
  for (const auto& m : meshes) n += static_cast<int>(m.size());
  return n;
}

// The three-stage formula with the midpoint eliminated (bvp4c).
class SimpsonPass final : public MeshPass {
 public:
  SimpsonPass(const Mpbvp& problem, const std::vector<Eigen::VectorXd>& meshes)
      : problem_(problem), system_(problem, meshes) {}
  NewtonSystem& system() override { return system_; }
  Eigen::VectorXd pack(const MpbvpSolution& s) const override { return system_.pack(s); }
  MpbvpSolution unpack(const Eigen::VectorXd& z) const override { return system_.unpack(z); }
  bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) override {
    solution_ = system_.unpack(z);
    return system_.node_slopes(z, F_, error) &&
           estimate_residuals(problem_, solution_, F_, out, &evaluations_, error);
  }
  std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, double tol) const override {
    return refine_simpson(solution_, res, tol);
  }
  MpbvpSolution carry(const Eigen::VectorXd&, const std::vector<Eigen::VectorXd>& meshes) const override {
    return interpolate(solution_, F_, meshes);
  }
  int rhs_evaluations() const override { return system_.rhs_evaluations() + evaluations_; }
  int points(const std::vector<Eigen::VectorXd>& meshes) const override { return count_points(meshes); }

 private:
  const Mpbvp& problem_;
  CollocationSystem system_;
  MpbvpSolution solution_;
  std::vector<Eigen::MatrixXd> F_;
  int evaluations_ = 0;
};

}  // namespace

std::unique_ptr<MeshPass> make_simpson_pass(const Mpbvp& problem, const std::vector<Eigen::VectorXd>& meshes) {
  return std::make_unique<SimpsonPass>(problem, meshes);
}

}  // namespace libopt::collocation
