#include "libopt/solvers/collocation.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "collocation_system.h"
#include "hermite.h"
#include "lobatto.h"
#include "stage_system.h"

namespace libopt {
namespace {

using collocation::CollocationSystem;
using collocation::HermiteInterval;
using collocation::LobattoTableau;
using collocation::StageSystem;

// Interior points of the five-point Lobatto rule on [0, 1]: the defect of
// the interpolant vanishes at the ends and the midpoint by construction.
constexpr double kLobattoInner = 0.32732683535398857;  // sqrt(21)/14

struct MeshResiduals {
  std::vector<Eigen::VectorXd> interval;  // per phase, per interval
  double max = 0.0;
};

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
std::vector<Eigen::VectorXd> refine(const MpbvpSolution& s, const MeshResiduals& res, double tol) {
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

// Residuals are small numbers: std::to_string's %f would print 0.000000.
std::string sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

int count_points(const std::vector<Eigen::VectorXd>& meshes) {
  int n = 0;
  for (const auto& m : meshes) n += static_cast<int>(m.size());
  return n;
}

// One mesh of a scheme: its Newton system, the defect per interval, the
// refined meshes and the solution carried onto them.
class MeshPass {
 public:
  virtual ~MeshPass() = default;
  virtual NewtonSystem& system() = 0;
  virtual Eigen::VectorXd pack(const MpbvpSolution& s) const = 0;
  virtual MpbvpSolution unpack(const Eigen::VectorXd& z) const = 0;
  // The defect of the converged z per interval (keeps the slopes for carry).
  virtual bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) = 0;
  virtual std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, double tol) const = 0;
  // The solution on new meshes, by the scheme's interpolant.
  virtual MpbvpSolution carry(const Eigen::VectorXd& z, const std::vector<Eigen::VectorXd>& meshes) const = 0;
  virtual int rhs_evaluations() const = 0;
  // Unknown points (nodes and stages) of these meshes, all phases.
  virtual int points(const std::vector<Eigen::VectorXd>& meshes) const = 0;
};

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
    return libopt::refine(solution_, res, tol);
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

// Lobatto IIIA with 4 or 5 stages, the interior stages as unknowns. The
// defect of the degree-s collocation polynomial is measured halfway
// between consecutive points; it is O(h^s), so an interval over the
// tolerance is split into the parts that rate predicts (2 to 4, with a
// 20 % margin), which saves passes without overshooting far.
class StagePass final : public MeshPass {
 public:
  StagePass(const Mpbvp& problem, const LobattoTableau& tableau, const std::vector<Eigen::VectorXd>& meshes)
      : problem_(problem), tableau_(tableau), system_(problem, tableau, meshes) {}
  NewtonSystem& system() override { return system_; }
  Eigen::VectorXd pack(const MpbvpSolution& s) const override { return system_.pack(s); }
  MpbvpSolution unpack(const Eigen::VectorXd& z) const override { return system_.unpack(z); }
  bool residuals(const Eigen::VectorXd& z, MeshResiduals& out, std::string* error) override {
    if (!system_.slopes(z, F_, error)) return false;
    const int s = tableau_.stages();
    const Eigen::VectorXd P = z.tail(problem_.num_parameters());
    out.interval.resize(problem_.num_phases());
    out.max = 0.0;
    Eigen::VectorXd u, du, f;
    for (int k = 0; k < problem_.num_phases(); ++k) {
      const Eigen::VectorXd& t = system_.meshes()[k];
      out.interval[k].resize(t.size() - 1);
      for (Eigen::Index i = 0; i + 1 < t.size(); ++i) {
        double r = 0.0;
        for (int l = 0; l + 1 < s; ++l) {
          const double theta = 0.5 * (tableau_.nodes()(l) + tableau_.nodes()(l + 1));
          system_.polynomial(k, i, theta, z, F_, &u, &du);
          ++evaluations_;
          if (!problem_.rhs(k, t(i) + theta * (t(i + 1) - t(i)), u, P, f, nullptr, nullptr, error)) return false;
          r = std::max(r, ((du - f).array().abs() / (1.0 + f.array().abs())).maxCoeff());
        }
        out.interval[k](i) = r;
        out.max = std::max(out.max, r);
      }
    }
    return true;
  }
  std::vector<Eigen::VectorXd> refine(const MeshResiduals& res, double tol) const override {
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
      const Eigen::VectorXd tau = collocation::stage_points(tableau_, meshes[k]);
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
  StageSystem system_;
  std::vector<Eigen::MatrixXd> F_;
  int evaluations_ = 0;
};

int stages_of(CollocationScheme scheme) {
  switch (scheme) {
    case CollocationScheme::kLobatto4: return 4;
    case CollocationScheme::kLobatto5: return 5;
    case CollocationScheme::kHermiteSimpson: break;
  }
  return 3;
}

}  // namespace

bool CollocationOptions::validate(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(residual_tolerance > 0 && residual_tolerance < 1))
    return fail("residual_tolerance must lie in (0, 1)");
  if (max_mesh_points < 4) return fail("max_mesh_points must be at least 4");
  if (max_refinements < 0) return fail("max_refinements must be non-negative");
  if (newton.max_iterations < 1) return fail("newton.max_iterations must be positive");
  if (!(newton.tolerance > 0)) return fail("newton.tolerance must be positive");
  return true;
}

std::string CollocationSummary::brief_report() const {
  std::ostringstream s;
  s << "collocation: " << to_string(status) << ", " << mesh_points << " mesh points, "
    << newton_iterations << " Newton iterations, " << refinements << " refinements, residual "
    << max_residual << ", boundary " << boundary_residual << ", " << wall_time_s << " s";
  return s.str();
}

std::string CollocationSummary::full_report() const {
  std::ostringstream s;
  s << brief_report() << "\n  message: " << message << "\n  rhs evaluations: " << rhs_evaluations
    << ", Jacobian evaluations: " << jacobian_evaluations;
  return s.str();
}

CollocationResult solve_collocation(const Mpbvp& problem, const MpbvpSolution& guess,
                                    const CollocationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CollocationResult result;
  CollocationSummary& sum = result.summary;
  auto finish = [&](Status status, std::string message) {
    sum.status = status;
    sum.message = std::move(message);
    sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  std::string why;
  if (!options.validate(&why)) return finish(Status::kInvalidInput, "invalid options: " + why);
  why = guess.check_shape(problem);
  if (!why.empty()) return finish(Status::kInvalidInput, "invalid guess: " + why);

  MpbvpSolution current = guess;
  std::vector<Eigen::VectorXd> meshes;
  for (const auto& p : guess.phases) meshes.push_back(p.tau);
  const int stages = stages_of(options.scheme);
  const std::optional<LobattoTableau> tableau =
      stages > 3 ? std::optional<LobattoTableau>(stages) : std::nullopt;

  for (int pass = 0;; ++pass) {
    std::unique_ptr<MeshPass> mesh;
    if (tableau)
      mesh = std::make_unique<StagePass>(problem, *tableau, meshes);
    else
      mesh = std::make_unique<SimpsonPass>(problem, meshes);
    sum.mesh_points = mesh->points(meshes);
    Eigen::VectorXd z = mesh->pack(current);
    // The residual at the solution comes with the defect estimate below.
    NewtonOptions newton = options.newton;
    newton.final_residual = false;
    const NewtonSummary ns = solve_newton(mesh->system(), z, newton);
    sum.newton_iterations += ns.iterations;
    sum.jacobian_evaluations += ns.jacobian_evaluations;
    sum.boundary_residual = 0.0;
    current = mesh->unpack(z);
    result.solution = current;
    if (ns.status != Status::kConverged) {
      sum.rhs_evaluations += mesh->rhs_evaluations();
      return finish(ns.status, "Newton on a mesh of " + std::to_string(sum.mesh_points) +
                                   " points: " + ns.message);
    }
    // Boundary residual at the solution.
    {
      std::vector<Eigen::VectorXd> ya, yb;
      for (const auto& p : current.phases) {
        ya.push_back(p.y.col(0));
        yb.push_back(p.y.col(p.y.cols() - 1));
      }
      Eigen::VectorXd g;
      if (problem.boundary(ya, yb, current.parameters, g, nullptr, &why))
        sum.boundary_residual = g.cwiseAbs().maxCoeff();
    }
    MeshResiduals res;
    const bool estimated = mesh->residuals(z, res, &why);
    sum.rhs_evaluations += mesh->rhs_evaluations();
    if (!estimated) return finish(Status::kNanDetected, "residual estimate failed: " + why);
    sum.max_residual = res.max;
    if (res.max <= options.residual_tolerance) {
      return finish(Status::kConverged, "converged: residual " + sci(res.max) +
                                            " <= " + sci(options.residual_tolerance));
    }
    if (pass >= options.max_refinements) {
      return finish(Status::kMaxIterations,
                    "residual " + sci(res.max) + " still above tolerance after " +
                        std::to_string(pass) + " mesh refinements");
    }
    const std::vector<Eigen::VectorXd> refined = mesh->refine(res, options.residual_tolerance);
    if (mesh->points(refined) > options.max_mesh_points) {
      return finish(Status::kMeshLimit,
                    "refinement needs " + std::to_string(mesh->points(refined)) +
                        " mesh points, more than max_mesh_points = " +
                        std::to_string(options.max_mesh_points) + " (residual " +
                        sci(res.max) + ")");
    }
    current = mesh->carry(z, refined);
    meshes = refined;
    ++sum.refinements;
  }
}

}  // namespace libopt
