#include <algorithm>
#include <cmath>
#include <limits>

#include "collocation_system.h"
#include "hermite.h"
#include "mesh_pass.h"

namespace libopt::collocation {
namespace {

// Interior points of the five-point Lobatto rule on [0, 1]: the defect of
// the interpolant vanishes at the ends and the midpoint by construction.
constexpr double kLobattoInner = 0.32732683535398857;  // sqrt(21)/14

// Relative defect |S' − F(τ, S)| / (1 + |F|) per interval, max over the
// two interior Lobatto points and the components; beside it the part of
// that defect rounding alone makes: S' takes (y_b − y_a) · 6s(1 − s)/h, so
// rounding of order ε (|y_a| + |y_b|) shows as that over h — a floor that
// rises as intervals shrink.
bool estimate_residuals(const Mpbvp& problem, const MpbvpSolution& s,
                        const std::vector<Eigen::MatrixXd>& F, MeshResiduals& out,
                        int* rhs_evaluations, TaskPool* pool, std::string* error) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  out.interval.resize(problem.num_phases());
  out.rounding.resize(problem.num_phases());
  out.tau.resize(problem.num_phases());
  for (int k = 0; k < problem.num_phases(); ++k) {
    const Eigen::Index M = s.phases[k].tau.size();
    out.tau[k] = s.phases[k].tau;
    out.interval[k].resize(M - 1);
    out.rounding[k].resize(M - 1);
  }
  const std::vector<IntervalIndex> intervals = intervals_of(out.tau);
  std::vector<Eigen::VectorXd> f(static_cast<size_t>(workers_of(pool)));
  // Each interval's defect into its own place (on the pool's threads).
  auto defect = [&](int worker, int g, std::string* why) {
    const auto [k, i] = intervals[static_cast<size_t>(g)];
    const auto& tau = s.phases[k].tau;
    const Eigen::VectorXd ya = s.phases[k].y.col(i), yb = s.phases[k].y.col(i + 1);
    const Eigen::VectorXd fa = F[k].col(i), fb = F[k].col(i + 1);
    const HermiteInterval cubic{ya, yb, fa, fb, tau(i + 1) - tau(i)};
    const Eigen::ArrayXd size = ya.array().abs() + yb.array().abs();
    Eigen::VectorXd& fw = f[static_cast<size_t>(worker)];
    double r = 0.0, rounding = 0.0;
    for (double sgn : {-1.0, 1.0}) {
      const double sp = 0.5 + sgn * kLobattoInner;
      if (!problem.rhs(k, tau(i) + sp * cubic.h, cubic.value(sp), s.parameters, fw, nullptr, nullptr, why))
        return false;
      const Eigen::ArrayXd scale = 1.0 + fw.array().abs();
      r = std::max(r, ((cubic.slope(sp) - fw).array().abs() / scale).maxCoeff());
      rounding = std::max(rounding, (eps * 6.0 * sp * (1.0 - sp) / cubic.h * size / scale).maxCoeff());
    }
    out.interval[k](i) = r;
    out.rounding[k](i) = rounding;
    return true;
  };
  *rhs_evaluations += 2 * static_cast<int>(intervals.size());
  if (!run_checked(pool, static_cast<int>(intervals.size()), defect, error)) return false;
  out.max = largest_defect(out.interval);
  return true;
}

// The three-stage formula's defect falls as h³ once the mesh resolves the
// solution; an interval whose defect was seen to fall at nearly that rate
// when it was cut (kResolvedRate) is cut into as many parts as the rate
// predicts for half the tolerance (at most kMostParts).
constexpr double kOrder = 3.0;
constexpr double kResolvedRate = 2.5;
constexpr int kMostParts = 8;
// An interval whose defect is within this factor of its rounding
// estimate sits at its floor: cutting it raises the defect. (Measured on
// the long-horizon LQ problem at 1e-9: at the floor the defect is 0.25 to
// 0.7 times the estimate, and each further halving doubles both.)
constexpr double kFloorFactor = 2.0;
// A cut predicted by the rate keeps the rounding estimate at most this
// share of the tolerance (the floor grows as 1/h).
constexpr double kRoundingShare = 1e-1;

// Where each interval of a mesh came from: the interval of the previous
// pass's mesh it lies in, and into how many parts each of those was cut.
struct Ancestry {
  std::vector<Eigen::Index> parent;  // per interval of this mesh
  std::vector<int> parts;            // per interval of the previous mesh
};

Ancestry ancestry(const Eigen::VectorXd& tau, const Eigen::VectorXd& before) {
  Ancestry a;
  a.parts.assign(static_cast<size_t>(before.size() - 1), 0);
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i + 1 < tau.size(); ++i) {
    const double mid = 0.5 * (tau(i) + tau(i + 1));
    while (j + 2 < before.size() && mid > before(j + 1)) ++j;
    a.parent.push_back(j);
    ++a.parts[static_cast<size_t>(j)];
  }
  return a;
}

// New meshes: intervals over tolerance split in two, or three when far
// over; or, where the defect is seen to fall at the formula's rate, into
// the parts that rate predicts — unless rounding would then approach the
// tolerance. An interval at its rounding floor is not cut at all (on the
// long-horizon LQ problem at 1e-9, cutting one such interval pass after
// pass doubled its defect each time, and the refinement ran away to the
// mesh limit); when only such intervals are over the tolerance the mesh
// comes back unchanged, and the solve ends at its precision limit.
std::vector<Eigen::VectorXd> refine_simpson(const MeshResiduals& res, const MeshResiduals* previous, double tol) {
  std::vector<Eigen::VectorXd> meshes;
  for (size_t k = 0; k < res.tau.size(); ++k) {
    const auto& tau = res.tau[k];
    const Ancestry a = previous ? ancestry(tau, previous->tau[k]) : Ancestry{};
    std::vector<double> t{tau(0)};
    for (Eigen::Index i = 0; i + 1 < tau.size(); ++i) {
      const double h = tau(i + 1) - tau(i);
      const double r = res.interval[k](i);
      int parts = r > 100.0 * tol ? 3 : r > tol ? 2 : 1;
      if (r <= kFloorFactor * res.rounding[k](i)) parts = 1;
      if (parts > 1 && previous) {
        const Eigen::Index j = a.parent[static_cast<size_t>(i)];
        const int cut = a.parts[static_cast<size_t>(j)];
        const double before = previous->interval[k](j);
        const double rate = cut > 1 ? std::log(before / r) / std::log(cut) : 0.0;
        const double floor_after = res.rounding[k](i) / kRoundingShare;
        if (rate >= kResolvedRate) {
          const double order = std::min(rate, kOrder);
          int predicted = static_cast<int>(std::ceil(std::pow(2.0 * r / tol, 1.0 / order)));
          predicted = std::clamp(predicted, parts, kMostParts);
          while (predicted > parts && predicted * floor_after > tol) --predicted;
          parts = predicted;
        }
      }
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
  SimpsonPass(const Mpbvp& problem, const std::vector<Eigen::VectorXd>& meshes, TaskPool* pool)
      : problem_(problem), system_(problem, meshes, pool) {}
  NewtonSystem& system() override { return system_; }
  Eigen::VectorXd pack(const MpbvpSolution& s) const override { return system_.pack(s); }
  MpbvpSolution unpack(const Eigen::VectorXd& z) const override { return system_.unpack(z); }
  bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) override {
    solution_ = system_.unpack(z);
    return system_.node_slopes(z, F_, error) &&
           estimate_residuals(problem_, solution_, F_, out, &evaluations_, system_.pool(), error);
  }
  std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, const MeshResiduals* previous,
                                      double tol) const override {
    return refine_simpson(res, previous, tol);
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

std::unique_ptr<MeshPass> make_simpson_pass(const Mpbvp& problem, const std::vector<Eigen::VectorXd>& meshes,
                                            TaskPool* pool) {
  return std::make_unique<SimpsonPass>(problem, meshes, pool);
}

}  // namespace libopt::collocation
