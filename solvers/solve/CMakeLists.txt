# libopt::solve — one call from a problem statement to a verified optimum:
# the strategy over the other back-ends, the default guess, verification
# (re-simulation with CVODES) and JSON round trips of guesses and results.
# Back-ends that are not built are skipped (asking for one is an error).
set(_solve_libs libopt::simulation)
set(_solve_defs)
if(TARGET libopt_direct)
  list(APPEND _solve_libs libopt::direct)
  list(APPEND _solve_defs LIBOPT_SOLVE_HAS_DIRECT=1)
else()
  list(APPEND _solve_defs LIBOPT_SOLVE_HAS_DIRECT=0)
endif()
if(TARGET libopt_collocation AND TARGET libopt_shooting AND TARGET libopt_continuation)
  list(APPEND _solve_libs libopt::collocation libopt::shooting libopt::continuation)
  list(APPEND _solve_defs LIBOPT_SOLVE_HAS_INDIRECT=1)
else()
  list(APPEND _solve_defs LIBOPT_SOLVE_HAS_INDIRECT=0)
endif()
libopt_add_module(solve
  SOURCES src/solve.cc src/solve_report.cc src/default_guess.cc src/verify.cc src/control_history.cc
          src/event_jump.cc src/indirect_steps.cc src/solve_json.cc src/parameter_analysis.cc src/ipopt_lock.cc
          src/reachability.cc
  PUBLIC_LIBS ${_solve_libs}
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(libopt_solve PRIVATE ${_solve_defs})
# Solves on a detected control structure: needs both paths.
if(TARGET libopt_direct AND TARGET libopt_collocation AND TARGET libopt_shooting AND TARGET libopt_continuation)
  target_sources(libopt_solve PRIVATE src/multi_arc_solve.cc)
endif()
