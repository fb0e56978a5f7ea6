# libopt_bench: runs the back-ends on the repository's problems, repeated
# with a warm-up, and reports medians and spreads (not part of the tests'
# pass/fail; a smoke test runs --quick). See benchmarks/README.md.
libopt_require("benchmark harness libopt_bench" libopt::riccati libopt::collocation libopt::shooting
  libopt::direct libopt::solve libopt::nlopt libopt::stage_mass)
add_executable(libopt_bench
  main.cc
  core_latency.cc
  report.cc
  cases.cc
  solver_outcomes.cc
  orbit_cases.cc
  lq_cases.cc
  staging_cases.cc
  vls_cases.cc
  vls3d_cases.cc
  scipy_cases.cc)
target_compile_definitions(libopt_bench PRIVATE
  LIBOPT_SCIPY_ORBIT_SCRIPT="${PROJECT_SOURCE_DIR}/benchmarks/scipy/orbit_transfer_solve_bvp.py")
target_link_libraries(libopt_bench PRIVATE libopt::solve libopt::vls libopt::stage_mass libopt::nlopt libopt::orbit_raising
  libopt::lqr libopt::riccati libopt::collocation libopt::shooting libopt::direct libopt_driver nlohmann_json::nlohmann_json
  Threads::Threads)
