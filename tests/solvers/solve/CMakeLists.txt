file(GLOB SOLVE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(solve_tests SOURCES ${SOLVE_TESTS}
  LIBS libopt::solve libopt::orbit_raising libopt::vls)
add_subdirectory(multi_arc)
