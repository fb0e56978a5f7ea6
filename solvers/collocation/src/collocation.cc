#include "libopt/solvers/collocation.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "libopt/solvers/task_pool.h"
#include "lobatto.h"
#include "mesh_pass.h"

namespace libopt {
namespace {

using collocation::LobattoTableau;
using collocation::MeshPass;
using collocation::MeshResiduals;

// Residuals are small numbers: std::to_string's %f would print 0.000000.
std::string sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

int stages_of(CollocationScheme scheme) {
  switch (scheme) {
    case CollocationScheme::kLobatto4: return 4;
    case CollocationScheme::kLobatto5: return 5;
    case CollocationScheme::kLobatto6: return 6;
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
  if (threads < 0 || threads > 1024) return fail("threads must lie in [0, 1024] (0: one per hardware thread)");
  return true;
}

std::string CollocationSummary::brief_report() const {
  std::ostringstream s;
  s << "collocation: " << to_string(status) << ", " << mesh_points << " mesh points, "
    << newton_iterations << " Newton iterations, " << refinements << " refinements, residual "
    << max_residual << ", boundary " << boundary_residual << ", " << wall_time_s << " s";
  if (threads > 1) s << " on " << threads << " threads";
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
  sum.threads = resolve_thread_count(options.threads);
  // One pool for every pass, kept for this thread's next solve.
  const std::shared_ptr<TaskPool> threads = sum.threads > 1 ? TaskPool::for_this_thread(sum.threads) : nullptr;
  TaskPool* const pool = threads.get();

  MeshResiduals previous;  // of the last pass (none before the first)
  for (int pass = 0;; ++pass) {
    std::unique_ptr<MeshPass> mesh;
    if (tableau)
      mesh = collocation::make_stage_pass(problem, *tableau, meshes, pool);
    else
      mesh = collocation::make_simpson_pass(problem, meshes, pool);
    sum.mesh_points = mesh->points(meshes);
    Eigen::VectorXd z = mesh->pack(current);
    // The residual at the solution comes with the defect estimate below.
    NewtonOptions newton = options.newton;
    newton.final_residual = false;
    const NewtonSummary ns = solve_newton(mesh->system(), z, newton, pool);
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
    log_if(options.newton.log, LogLevel::kDebug,
           "mesh pass " + std::to_string(pass) + ": " + std::to_string(sum.mesh_points) + " points, " +
               std::to_string(ns.iterations) + " Newton iterations, residual " + sci(res.max));
    if (res.max <= options.residual_tolerance) {
      return finish(Status::kConverged, "converged: residual " + sci(res.max) +
                                            " <= " + sci(options.residual_tolerance));
    }
    if (pass >= options.max_refinements) {
      return finish(Status::kMaxIterations,
                    "residual " + sci(res.max) + " still above tolerance after " +
                        std::to_string(pass) + " mesh refinements");
    }
    const std::vector<Eigen::VectorXd> refined =
        mesh->refine(res, pass > 0 ? &previous : nullptr, options.residual_tolerance);
    if (mesh->points(refined) == sum.mesh_points) {
      return finish(Status::kPrecisionLimit,
                    "residual " + sci(res.max) + " above tolerance " + sci(options.residual_tolerance) +
                        ", but every interval over it is at its rounding floor (a finer mesh only raises "
                        "the defect): the tolerance is below what double precision attains on this "
                        "problem; loosen residual_tolerance");
    }
    if (mesh->points(refined) > options.max_mesh_points) {
      return finish(Status::kMeshLimit,
                    "refinement needs " + std::to_string(mesh->points(refined)) +
                        " mesh points, more than max_mesh_points = " +
                        std::to_string(options.max_mesh_points) + " (residual " +
                        sci(res.max) + ")");
    }
    current = mesh->carry(z, refined);
    meshes = refined;
    previous = std::move(res);
    ++sum.refinements;
  }
}

}  // namespace libopt
