#pragma once
// Published staging designs used as references: Tewari's Examples 8.5
// (two stages, second-stage exhaust velocity 1.5 and 1.75 times the first's)
// and 8.6 (three stages), 5000 kg payload, 9.5 km/s ideal Δv, solid first
// stage of I_sp = 200 s. See docs/stage-mass.md.

#include <string>
#include <vector>

#include "libopt/problems/stage_mass/staging_problem.h"

namespace libopt {
namespace stage_mass {

struct StagingDesign {
  std::string name;  // e.g. "tewari_8_6"
  StagingProblem problem;
};

// tewari_8_5_beta2_1_5, tewari_8_5_beta2_1_75, tewari_8_6, in that order.
std::vector<StagingDesign> tewari_designs();

}  // namespace stage_mass
}  // namespace libopt
