#pragma once
// The lecture's reference vehicles (Tewari Examples 8.4–8.6), for the tests.
#include <vector>

#include "libopt/problems/stage_mass/staging_problem.h"
#include "libopt/problems/stage_mass/tradeoff.h"

namespace stage_mass_test {

using libopt::stage_mass::kStandardGravity;
using libopt::stage_mass::StageMasses;
using libopt::stage_mass::StagingProblem;

// Table 1 (Example 8.4): three stages plus boosters, 13 km/s.
inline StageMasses table1_vehicle() {
  return StageMasses::from_initial_final({2363.3, 2844.9, 2844.9, 4463.6},
                                         {109426.68, 52847.73, 19806.11, 6046.91},
                                         {54426.68, 23869.02, 7010.05, 1478.10}, 1134.2061);
}
inline const std::vector<double> kTable1DmLdms = {-0.008295, -0.033136, -0.132791, -1.0};
inline const std::vector<double> kTable1DmLdmp = {0.008209, 0.012165, 0.021458, 0.147768};

// Example 8.5: two stages, 9.5 km/s, 5000 kg, solid first stage I_sp = 200 s.
inline StagingProblem two_stage(double beta2) {
  const double ve1 = 200 * kStandardGravity;
  return StagingProblem{{ve1, beta2 * ve1}, {0.07, 0.05}, 9500.0, 5000.0};
}
// Example 8.6: three stages, β2 = 1.5, β3 = 1.75.
inline StagingProblem three_stage() {
  const double ve1 = 200 * kStandardGravity;
  return StagingProblem{{ve1, 1.5 * ve1, 1.75 * ve1}, {0.07, 0.05, 0.05}, 9500.0, 5000.0};
}

}  // namespace stage_mass_test
