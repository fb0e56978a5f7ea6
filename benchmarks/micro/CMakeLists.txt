# Google Benchmark micro-benchmarks of the hot paths: a phase's dynamics in
# double, its AD Jacobian and Hessian blocks, the control solve, the
# generated MPBVP right-hand side with Jacobians, and one collocation
# Newton system evaluation.
find_package(benchmark REQUIRED)
add_executable(libopt_micro_bench micro.cc)
target_link_libraries(libopt_micro_bench PRIVATE libopt::vls libopt::orbit_raising benchmark::benchmark)
