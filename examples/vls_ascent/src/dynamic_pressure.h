#pragma once
// The dynamic pressure of an ascent, for the summary and the cap check
// (the re-simulation itself is libopt::verify's).
#include <Eigen/Core>

#include "libopt/trajectory.h"
#include "libopt/problems/vls/vehicle.h"

namespace vls_ascent {

// q = ½ ρ(h) |v − ω × r|² at a state (r, σ, u, v, m), Pa.
double dynamic_pressure(const libopt::vls::Configuration& c, const Eigen::VectorXd& x);

// Largest dynamic pressure along the trajectory's points (Pa).
double max_dynamic_pressure(const libopt::vls::Configuration& c,
                            const libopt::OcpTrajectory& trajectory);

}  // namespace vls_ascent
