libopt_add_test(riccati_tests SOURCES riccati_test.cc LIBS libopt::riccati)
