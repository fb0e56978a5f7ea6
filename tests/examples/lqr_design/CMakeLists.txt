libopt_require("lqr_design tests" lqr_design lqr_design_cases)
libopt_add_test(lqr_design_tests
  SOURCES rendezvous_tables_test.cc vlm_case_test.cc lqr_design_driver_test.cc
  LIBS lqr_design_cases)
# The driver tests run the built executable.
target_compile_definitions(lqr_design_tests PRIVATE LQR_DESIGN_EXE="$<TARGET_FILE:lqr_design>")
add_dependencies(lqr_design_tests lqr_design)
