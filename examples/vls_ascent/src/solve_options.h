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

}  // namespace vls_ascent
