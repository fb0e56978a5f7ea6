# libopt_driver: support for command-line programs built on libopt (the
# drivers in examples/, the benchmark harness libopt_bench): common options
# and exit codes, strict TOML configs, atomic output directories, plots.
# Not installed.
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

# The plot script is installed under share/libopt; a driver looks for it
# relative to its own executable first (bin/ → share/libopt/plot.py, so a
# moved installation keeps working), then in this source tree (only for a
# driver run from this build tree's examples/), then at the configured install path.
set(LIBOPT_PLOT_SCRIPT_DESTINATION "${CMAKE_INSTALL_DATADIR}/libopt")
file(RELATIVE_PATH plot_script_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/libopt/plot.py")
target_compile_definitions(libopt_driver PRIVATE
  LIBOPT_PLOT_SCRIPT_FROM_BINDIR="${plot_script_from_bindir}"
  LIBOPT_PLOT_SCRIPT_SOURCE="${PROJECT_SOURCE_DIR}/tools/plot.py"
  LIBOPT_DRIVER_BUILD_DIR="${PROJECT_BINARY_DIR}/examples"
  LIBOPT_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/libopt/plot.py")
if(LIBOPT_BUILD_EXAMPLES)
  install(FILES "${PROJECT_SOURCE_DIR}/tools/plot.py" DESTINATION "${LIBOPT_PLOT_SCRIPT_DESTINATION}")
endif()
