file(GLOB DRIVER_SUPPORT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/driver_*_test.cc")
libopt_add_test(driver_support_tests SOURCES ${DRIVER_SUPPORT_TESTS} LIBS libopt_driver)
# Per-driver tests (exit codes, outputs) live in one folder per driver; each
# is skipped (STATUS message) when its driver was not built.
foreach(driver lqr_design stage_mass orbit_raising vls_ascent vls_sweep sounding_rocket)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt")
    add_subdirectory(${driver})
  endif()
endforeach()
# Hostile input to the four executables (run as programs: exit codes, stderr, files).
if(TARGET orbit_raising AND TARGET stage_mass AND TARGET lqr_design AND TARGET vls_ascent)
  libopt_add_test(hostile_input_tests SOURCES hostile_input_test.cc LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(hostile_input_tests PRIVATE
    ORBIT_RAISING_EXE="$<TARGET_FILE:orbit_raising>" STAGE_MASS_EXE="$<TARGET_FILE:stage_mass>"
    LQR_DESIGN_EXE="$<TARGET_FILE:lqr_design>" VLS_ASCENT_EXE="$<TARGET_FILE:vls_ascent>")
  add_dependencies(hostile_input_tests orbit_raising stage_mass lqr_design vls_ascent)
endif()
