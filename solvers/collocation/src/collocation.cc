#include "libopt/solvers/collocation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "collocation_system.h"
#include "hermite.h"

namespace libopt {
namespace {

using collocation::CollocationSystem;
using collocation::HermiteInterval;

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

  for (int pass = 0;; ++pass) {
    sum.mesh_points = count_points(meshes);
    CollocationSystem system(problem, meshes);
    Eigen::VectorXd z = system.pack(current);
    // The residual at the solution comes with the defect estimate below.
    NewtonOptions newton = options.newton;
    newton.final_residual = false;
    const NewtonSummary ns = solve_newton(system, z, newton);
    sum.newton_iterations += ns.iterations;
    sum.jacobian_evaluations += ns.jacobian_evaluations;
    sum.boundary_residual = 0.0;
    current = system.unpack(z);
    result.solution = current;
    if (ns.status != Status::kConverged) {
      sum.rhs_evaluations += system.rhs_evaluations();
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
    std::vector<Eigen::MatrixXd> F;
    MeshResiduals res;
    int evaluations = 0;
    if (!system.node_slopes(z, F, &why) ||
        !estimate_residuals(problem, current, F, res, &evaluations, &why)) {
      sum.rhs_evaluations += system.rhs_evaluations() + evaluations;
      return finish(Status::kNanDetected, "residual estimate failed: " + why);
    }
    sum.rhs_evaluations += system.rhs_evaluations() + evaluations;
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
    const std::vector<Eigen::VectorXd> refined = refine(current, res, options.residual_tolerance);
    if (count_points(refined) > options.max_mesh_points) {
      return finish(Status::kMeshLimit,
                    "refinement needs " + std::to_string(count_points(refined)) +
                        " mesh points, more than max_mesh_points = " +
                        std::to_string(options.max_mesh_points) + " (residual " +
                        sci(res.max) + ")");
    }
    current = interpolate(current, F, refined);
    meshes = refined;
    ++sum.refinements;
  }
}

}  // namespace libopt
