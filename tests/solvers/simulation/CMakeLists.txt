libopt_add_test(simulation_tests SOURCES ode_integrator_test.cc LIBS libopt::simulation Threads::Threads)
