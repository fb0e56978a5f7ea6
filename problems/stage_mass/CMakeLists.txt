# libopt::stage_mass — stage-mass optimisation (docs/stage-mass.md): trade-off
# derivatives at constant Δv and the optimal payload-ratio distribution.
# Depends on libopt::core only; it states the NLP, it never calls a solver.
libopt_add_module(stage_mass
  SOURCES
    src/input_checks.cc
    src/tradeoff.cc
    src/staging_problem.cc
    src/staging_nlp.cc
    src/staging_nlp_solve.cc
    src/designs.cc
    src/scalar_root.cc
    src/optimality.cc
    src/lagrange.cc
    src/sweep.cc)
