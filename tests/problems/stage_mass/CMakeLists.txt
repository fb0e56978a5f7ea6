libopt_add_test(stage_mass_problem_tests
  SOURCES scratch_test.cc
  LIBS libopt::stage_mass)
