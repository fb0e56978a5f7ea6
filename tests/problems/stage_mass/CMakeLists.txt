libopt_add_test(stage_mass_problem_tests
  SOURCES
    rocket_equation_test.cc
    tradeoff_test.cc
    staging_problem_test.cc
    scalar_root_test.cc
    optimality_test.cc
    staging_nlp_test.cc
    lagrange_test.cc
    sweep_test.cc
  LIBS libopt::stage_mass)
