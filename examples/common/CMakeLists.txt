# Driver support shared by every command-line program (not installed).
add_library(libopt_driver STATIC
  src/config.cc
  src/config_guard.cc
  src/output.cc
  src/output_directory.cc
  src/signal_cleanup.cc
  src/plot.cc
  src/cli.cc
)
target_include_directories(libopt_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(libopt_driver PUBLIC libopt::core tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(libopt_driver PRIVATE
  LIBOPT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot.py")
