libopt_require("sounding_rocket driver tests" sounding_rocket)
libopt_add_test(sounding_rocket_driver_tests SOURCES sounding_rocket_driver_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(sounding_rocket_driver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(sounding_rocket_driver_tests PRIVATE
  SOUNDING_ROCKET_EXE="$<TARGET_FILE:sounding_rocket>")
add_dependencies(sounding_rocket_driver_tests sounding_rocket)
