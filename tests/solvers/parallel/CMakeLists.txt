libopt_add_test(parallel_tests SOURCES task_pool_test.cc LIBS libopt::parallel)
