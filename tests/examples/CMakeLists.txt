file(GLOB DRIVER_SUPPORT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/driver_*_test.cc")
libopt_add_test(driver_support_tests SOURCES ${DRIVER_SUPPORT_TESTS} LIBS libopt_driver)
# Per-driver tests (exit codes, outputs) live in one folder per driver; each
# is skipped (STATUS message) when its driver was not built.
foreach(driver lqr_design stage_mass orbit_raising vls_ascent vls_sweep)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt")
    add_subdirectory(${driver})
  endif()
endforeach()
