#include <algorithm>
#include <cmath>

#include "mesh_pass.h"
#include "stage_system.h"

namespace libopt::collocation {
namespace {

// Lobatto IIIA with 4 to 6 stages, the interior stages as unknowns. The
// defect of the degree-s collocation polynomial is measured halfway
// between consecutive points; it is O(h^s), so an interval over the
// tolerance is split into the parts that rate predicts (2 to 8, with a
// 20 % margin), which saves passes without overshooting far.
class StagePass final : public MeshPass {
 public:
  StagePass(const Mpbvp& problem, const LobattoTableau& tableau, const std::vector<Eigen::VectorXd>& meshes,
            TaskPool* pool)
      : problem_(problem), tableau_(tableau), system_(problem, tableau, meshes, pool), intervals_(intervals_of(meshes)) {}
  NewtonSystem& system() override { return system_; }
  Eigen::VectorXd pack(const MpbvpSolution& s) const override { return system_.pack(s); }
  MpbvpSolution unpack(const Eigen::VectorXd& z) const override { return system_.unpack(z); }
  bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) override {
    if (!system_.slopes(z, F_, error)) return false;
    const int s = tableau_.stages();
    const Eigen::VectorXd P = z.tail(problem_.num_parameters());
    out.interval.resize(problem_.num_phases());
    for (int k = 0; k < problem_.num_phases(); ++k) out.interval[k].resize(system_.meshes()[k].size() - 1);
    TaskPool* pool = system_.pool();
    std::vector<Scratch> scratch(static_cast<size_t>(workers_of(pool)));
    // Each interval's defect into its own place (on the pool's threads).
    auto defect = [&](int worker, int g, std::string* why) {
      const auto [k, i] = intervals_[static_cast<size_t>(g)];
      const Eigen::VectorXd& t = system_.meshes()[k];
      Scratch& w = scratch[static_cast<size_t>(worker)];
      double r = 0.0;
      for (int l = 0; l + 1 < s; ++l) {
        const double theta = 0.5 * (tableau_.nodes()(l) + tableau_.nodes()(l + 1));
        system_.polynomial(k, i, theta, z, F_, &w.u, &w.du);
        if (!problem_.rhs(k, t(i) + theta * (t(i + 1) - t(i)), w.u, P, w.f, nullptr, nullptr, why)) return false;
        r = std::max(r, ((w.du - w.f).array().abs() / (1.0 + w.f.array().abs())).maxCoeff());
      }
      out.interval[k](i) = r;
      return true;
    };
    evaluations_ += static_cast<int>(intervals_.size()) * (s - 1);
    if (!run_checked(pool, static_cast<int>(intervals_.size()), defect, error)) return false;
    out.max = largest_defect(out.interval);
    return true;
  }
  std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, const MeshResiduals*, double tol) const override {
    const double order = tableau_.stages();
    std::vector<Eigen::VectorXd> meshes;
    for (size_t k = 0; k < res.interval.size(); ++k) {
      const Eigen::VectorXd& tau = system_.meshes()[k];
      std::vector<double> t{tau(0)};
      for (Eigen::Index i = 0; i + 1 < tau.size(); ++i) {
        const double h = tau(i + 1) - tau(i), r = res.interval[k](i);
        const int parts = r > tol ? std::clamp(static_cast<int>(std::ceil(1.2 * std::pow(r / tol, 1.0 / order))), 2, 8) : 1;
        for (int p = 1; p < parts; ++p) t.push_back(tau(i) + h * p / parts);
        t.push_back(tau(i + 1));
      }
      meshes.push_back(Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size())));
    }
    return meshes;
  }
  MpbvpSolution carry(const Eigen::VectorXd& z, const std::vector<Eigen::VectorXd>& meshes) const override {
    MpbvpSolution out;
    out.parameters = z.tail(problem_.num_parameters());
    Eigen::VectorXd u;
    for (int k = 0; k < problem_.num_phases(); ++k) {
      const Eigen::VectorXd& old = system_.meshes()[k];
      const Eigen::VectorXd tau = stage_points(tableau_, meshes[k]);
      MpbvpPhaseMesh m;
      m.tau = tau;
      m.y.resize(problem_.dimension(k), tau.size());
      Eigen::Index i = 0;
      for (Eigen::Index j = 0; j < tau.size(); ++j) {
        while (i + 2 < old.size() && tau(j) > old(i + 1)) ++i;
        system_.polynomial(k, i, (tau(j) - old(i)) / (old(i + 1) - old(i)), z, F_, &u, nullptr);
        m.y.col(j) = u;
      }
      out.phases.push_back(std::move(m));
    }
    return out;
  }
  int rhs_evaluations() const override { return system_.rhs_evaluations() + evaluations_; }
  int points(const std::vector<Eigen::VectorXd>& meshes) const override {
    int n = 0;
    for (const auto& m : meshes) n += static_cast<int>(m.size() - 1) * (tableau_.stages() - 1) + 1;
    return n;
  }

 private:
  const Mpbvp& problem_;
  const LobattoTableau& tableau_;
  struct Scratch {
    Eigen::VectorXd u, du, f;
  };
  StageSystem system_;
  std::vector<IntervalIndex> intervals_;
  std::vector<Eigen::MatrixXd> F_;
  int evaluations_ = 0;
};

}  // namespace

std::unique_ptr<MeshPass> make_stage_pass(const Mpbvp& problem, const LobattoTableau& tableau,
                                          const std::vector<Eigen::VectorXd>& meshes, TaskPool* pool) {
  return std::make_unique<StagePass>(problem, tableau, meshes, pool);
}

}  // namespace libopt::collocation
