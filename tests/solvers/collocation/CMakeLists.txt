libopt_require("collocation tests" libopt::riccati)
file(GLOB COLLOCATION_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(collocation_tests SOURCES ${COLLOCATION_TESTS}
  LIBS libopt::collocation libopt::orbit_raising libopt::lqr libopt::riccati)
target_include_directories(collocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
