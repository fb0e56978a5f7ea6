libopt_require("continuation tests" libopt::collocation)
file(GLOB CONTINUATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(continuation_tests SOURCES ${CONTINUATION_TESTS}
  LIBS libopt::continuation libopt::collocation libopt::orbit_raising)
