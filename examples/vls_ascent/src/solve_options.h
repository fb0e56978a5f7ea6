#pragma once
// Shared by the planar and the 3-D solve (ascent_solver.cc,
// ascent3d_solver.cc): the driver's settings as options of libopt::solve
// (throws std::invalid_argument for an unknown method), and the steps of a
// solve in words ("direct, then collocation (from direct)"). A header of
// its own so that ascent_solver.h does not bring libopt::SolveOptions
// next to vls_ascent::SolveOptions.
#include <string>

#include "ascent_solver.h"
#include "libopt/solve.h"

namespace vls_ascent {

libopt::SolveOptions solve_options(const SolveOptions& options);
std::string strategy_of(const libopt::SolveResult& result);

// For a cold start without a dynamic-pressure cap: the first direct mesh
// restarted under Ipopt's monotone barrier rule after 40 adaptive
// iterations (DirectOptions::barrier_restart_iterations). The adaptive
// rule is chaotic on these cold starts: planar vls-4stage took 240
// iterations (20 s) against 59 (0.8 s) with the restart, the 3-D one 28 to
// 494 for orbits 5 to 40 km apart (docs/vls-ascent.md, docs/sweep.md).
// Not under a cap, where the restart ended at a worse local optimum
// (45 kPa: t_f 330.517 s against 330.508 s).
void restart_slow_cold_start(const SolveOptions& options, libopt::SolveOptions* solve);

}  // namespace vls_ascent
