libopt_require("orbit_raising driver tests" orbit_raising)
libopt_add_test(orbit_raising_driver_tests SOURCES orbit_raising_driver_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(orbit_raising_driver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(orbit_raising_driver_tests PRIVATE
  ORBIT_RAISING_EXE="$<TARGET_FILE:orbit_raising>")
add_dependencies(orbit_raising_driver_tests orbit_raising)
