libopt_require("shooting tests" libopt::collocation)
file(GLOB SHOOTING_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(shooting_tests SOURCES ${SHOOTING_TESTS}
  LIBS libopt::shooting libopt::collocation libopt::orbit_raising)
