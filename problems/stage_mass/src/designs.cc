#include "libopt/problems/stage_mass/designs.h"

namespace libopt {
namespace stage_mass {

std::vector<StagingDesign> tewari_designs() {
  const double ve1 = 200 * kStandardGravity;  // solid first stage, I_sp = 200 s
  return {
      {"tewari_8_5_beta2_1_5", StagingProblem{{ve1, 1.5 * ve1}, {0.07, 0.05}, 9500.0, 5000.0}},
      {"tewari_8_5_beta2_1_75", StagingProblem{{ve1, 1.75 * ve1}, {0.07, 0.05}, 9500.0, 5000.0}},
      {"tewari_8_6", StagingProblem{{ve1, 1.5 * ve1, 1.75 * ve1}, {0.07, 0.05, 0.05}, 9500.0, 5000.0}},
  };
}

}  // namespace stage_mass
}  // namespace libopt
