#include <cstdio>
#include <catch2/catch.hpp>
#include "cases.h"
#include "libopt/problems/stage_mass/lagrange.h"
#include "libopt/problems/stage_mass/sweep.h"
using namespace libopt::stage_mass;
TEST_CASE("scratch") {
  auto v = stage_mass_test::table1_vehicle();
  auto c = tradeoff_closed_form(v), a = tradeoff_autodiff(v);
  for (int k = 0; k < 4; ++k) printf("%d %.9f %.9f | %.3e %.3e | %.3e %.3e\n", k, c.dmL_dms[k], c.dmL_dmp[k],
     c.dmL_dms[k]-a.dmL_dms[k], c.dmL_dmp[k]-a.dmL_dmp[k], c.dmL_dms[k]-stage_mass_test::kTable1DmLdms[k], c.dmL_dmp[k]-stage_mass_test::kTable1DmLdmp[k]);
  for (auto p : {stage_mass_test::two_stage(1.5), stage_mass_test::two_stage(1.75), stage_mass_test::three_stage()}) {
    auto l = solve_lagrange(p);
    printf("L  %s | interior feasible %d l0 %.6f\n", l.solution.BriefReport().c_str(), l.interior.feasible, l.interior.lambda[0]);
    auto s = solve_sweep(p);
    printf("S  %s evals %d levels %zu\n", s.solution.BriefReport().c_str(), s.solution.evaluations, s.levels.size());
    for (size_t i = 0; i < s.solution.lambda.size(); ++i) printf("   diff %.3e\n", s.solution.lambda[i]-l.solution.lambda[i]);
  }
}
