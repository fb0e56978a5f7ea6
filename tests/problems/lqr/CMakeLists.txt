libopt_add_test(lqr_problem_tests
  SOURCES rendezvous_test.cc response_metrics_test.cc vlm_table_test.cc pitch_design_test.cc
          pitch_simulation_test.cc
  LIBS libopt::lqr)
