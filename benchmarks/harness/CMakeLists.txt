# libopt_bench: runs the back-ends on the repository's problems, repeated
# with a warm-up, and reports medians and spreads (not part of the tests'
# pass/fail; a smoke test runs --quick).
add_executable(libopt_bench main.cc cases.cc)
target_link_libraries(libopt_bench PRIVATE vls_ascent_lib libopt::orbit_raising libopt::lqr
  libopt::riccati libopt::collocation libopt::shooting libopt::direct libopt_driver Threads::Threads)
