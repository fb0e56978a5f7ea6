libopt_require("direct tests" libopt::collocation)
file(GLOB DIRECT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
libopt_add_test(direct_tests SOURCES ${DIRECT_TESTS}
  LIBS libopt::direct libopt::parallel libopt::collocation libopt::orbit_raising libopt::vls)
# The sparsity tests drive the (Ipopt-free) transcription directly.
target_include_directories(direct_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/common ${PROJECT_SOURCE_DIR}/solvers/direct/src)
# Counts the process's heap allocations (an interposed malloc, or
# AddressSanitizer's hooks), so it is its own executable.
libopt_add_test(direct_allocation_tests SOURCES callback_allocations.cc
  LIBS libopt::direct libopt::parallel libopt::vls)
target_include_directories(direct_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/solvers/direct/src)
