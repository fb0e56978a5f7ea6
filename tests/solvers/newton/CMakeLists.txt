libopt_add_test(newton_tests SOURCES sparse_lu_test.cc condensed_lu_test.cc newton_test.cc LIBS libopt::newton)
