file(GLOB VLS_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(vls_problem_tests SOURCES ${VLS_TESTS} LIBS libopt::vls)
