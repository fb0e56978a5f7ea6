libopt_require("stage_mass tests" stage_mass stage_mass_cases)
libopt_add_test(stage_mass_cases_tests
  SOURCES cases_test.cc settings_test.cc
  LIBS stage_mass_cases)

# Runs the built executable (exit codes, files written).
libopt_add_test(stage_mass_driver_tests
  SOURCES driver_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(stage_mass_driver_tests PRIVATE
  STAGE_MASS_EXE="$<TARGET_FILE:stage_mass>")
add_dependencies(stage_mass_driver_tests stage_mass)
