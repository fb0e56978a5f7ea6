libopt_add_test(nlopt_minimize_tests
  SOURCES nlopt_minimize_test.cc
  LIBS libopt::nlopt)
