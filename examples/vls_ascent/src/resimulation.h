#pragma once
// Independent check of an ascent: the recovered control history β(t) is
// flown again through the state equations alone with CVODES at tight
// tolerance (no costates, no collocation), stage by stage with the mass
// drops, and the arrival is compared with the target orbit.
#include <string>

#include "libopt/indirect.h"
#include "libopt/problems/vls/vehicle.h"

namespace vls_ascent {

struct ResimulationError {
  bool ok = false;
  std::string message;
  double r_m = 0.0, u_mps = 0.0, v_mps = 0.0;  // arrival minus target
  Eigen::VectorXd final_state;
};

ResimulationError resimulate(const libopt::vls::Configuration& c, const libopt::OcpProblem& problem,
                             const libopt::OcpTrajectory& trajectory);

// Largest dynamic pressure along the trajectory's nodes (Pa).
double max_dynamic_pressure(const libopt::vls::Configuration& c,
                            const libopt::OcpTrajectory& trajectory);

}  // namespace vls_ascent
