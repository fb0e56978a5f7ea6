# Google Benchmark micro-benchmarks of the hot paths: a phase's dynamics in
# double, its AD Jacobian and Hessian blocks, the control solve, the
# generated MPBVP right-hand side, and one collocation Newton step.
libopt_require("micro-benchmarks" libopt::collocation)
find_package(benchmark REQUIRED)
add_executable(libopt_micro_bench micro.cc)
target_link_libraries(libopt_micro_bench PRIVATE libopt::vls libopt::orbit_raising libopt::collocation
  benchmark::benchmark)
# One Newton step uses the collocation solver's private equations.
target_include_directories(libopt_micro_bench PRIVATE ${PROJECT_SOURCE_DIR}/solvers/collocation/src)
