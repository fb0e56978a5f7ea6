# lqr_design — the LQR gain-design driver (specs/lqr-gain-design.md).
# The case computations live in a small static library so the tests run
# exactly the code the driver runs.
add_library(lqr_design_cases STATIC
  src/rendezvous_case.cc
  src/vlm_case.cc
  src/case_config.cc
  src/case_output.cc)
target_include_directories(lqr_design_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lqr_design_cases PUBLIC libopt::lqr libopt::riccati libopt::simulation
                      libopt_driver)

add_executable(lqr_design src/main.cc)
target_link_libraries(lqr_design PRIVATE lqr_design_cases)
install(TARGETS lqr_design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
