#pragma once
// Collocation back-end for the MPBVP (libopt/mpbvp.h): the three-stage
// Lobatto IIIA formula (Hermite–Simpson, fourth order, a C¹ cubic
// interpolant per interval) as in MATLAB's bvp4c (Shampine, Kierzenka,
// Reichelt), with
//  - residual control: the interpolant's defect S' − F(τ, S) relative to
//    1 + |F|, measured at the interior Lobatto points of every interval;
//  - mesh refinement where that residual exceeds the tolerance: split in
//    two or three, or (once an interval's defect is seen to fall at the
//    formula's rate) into the parts that rate predicts; an interval whose
//    defect is at its rounding floor is not split, and when only such
//    intervals are left over the tolerance the solve ends
//    Status::kPrecisionLimit (the solution it has, and a message);
//  - damped Newton on the sparse system, factorised by UMFPACK or KLU.

#include <string>

#include "libopt/logging.h"
#include "libopt/mpbvp.h"
#include "libopt/solvers/newton.h"
#include "libopt/status.h"

namespace libopt {

// The collocation formula. kHermiteSimpson: three-stage Lobatto IIIA with
// the midpoint eliminated (bvp4c; fourth order, C¹ cubic interpolant, its
// defect O(h³)). kLobatto4 / kLobatto5 / kLobatto6: four / five / six
// stages with the interior stage values as unknowns (orders 6, 8 and 10 at
// the interval ends, the collocation polynomial's defect O(h^s)): far fewer
// points for the same tolerance on smooth problems (the orbit transfer at
// 1e-8: 1069 / 655 / 365 / 246 points from three to six stages). A state
// or control with corners wants the lower orders: its defect falls at the
// formula's rate only once the corners are resolved. The returned solution then holds
// every point (nodes and stages) as its mesh; started again from it (a
// continuation step), every point becomes an interval end, so the mesh
// grows by s − 1 per restart: resample such a guess onto fewer points first.
enum class CollocationScheme { kHermiteSimpson, kLobatto4, kLobatto5, kLobatto6 };

struct CollocationOptions {
  CollocationScheme scheme = CollocationScheme::kHermiteSimpson;
  double residual_tolerance = 1e-7;  // max relative defect of the interpolant
  int max_mesh_points = 20000;       // all phases together
  int max_refinements = 25;
  NewtonOptions newton;              // per mesh
  // Threads evaluating the points and intervals (and, for four to six
  // stages, condensing the intervals' blocks; the sparse factorisation
  // runs on one). The caller's thread and threads − 1 workers; 0: one per
  // hardware thread; at most 1024. Every value, iterate and mesh is the same, bit
  // for bit, for any count: each point and interval is computed alone into
  // its own place, and whatever sums over them sums in a fixed order.
  int threads = 1;
  // Checks the options; on failure returns false and says why.
  bool validate(std::string* why) const;
};

struct CollocationSummary {
  Status status = Status::kSolverFailure;
  std::string message;
  int newton_iterations = 0;        // over all meshes
  int refinements = 0;
  int mesh_points = 0;              // final, all phases
  int rhs_evaluations = 0;
  int jacobian_evaluations = 0;
  double max_residual = 0.0;        // final relative defect
  double boundary_residual = 0.0;   // max |g| at the solution
  double wall_time_s = 0.0;
  int threads = 1;                  // CollocationOptions::threads resolved
  std::string brief_report() const;
  std::string full_report() const;
};

struct CollocationResult {
  MpbvpSolution solution;
  CollocationSummary summary;
};

// Solves `problem` from `guess` (any mesh; it becomes the initial mesh).
CollocationResult solve_collocation(const Mpbvp& problem, const MpbvpSolution& guess,
                                    const CollocationOptions& options = {});

}  // namespace libopt
