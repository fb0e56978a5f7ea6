libopt_require("vls_ascent tests" vls_ascent vls_ascent_lib)
libopt_add_test(vls_ascent_tests SOURCES ascent_solver_test.cc vls_ascent_driver_test.cc staging_test.cc
  LIBS vls_ascent_lib)
target_include_directories(vls_ascent_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(vls_ascent_tests PRIVATE VLS_ASCENT_EXE="$<TARGET_FILE:vls_ascent>")
add_dependencies(vls_ascent_tests vls_ascent)
# The 3-D ascent against the planar model (a few seconds per case).
libopt_add_test(vls_ascent3d_tests SOURCES ascent3d_solver_test.cc LIBS vls_ascent_lib)
