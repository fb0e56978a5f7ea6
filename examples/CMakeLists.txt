# Command-line drivers, built on the driver support library (../driver:
# CLI options, TOML config checking, atomic output files, JSON/CSV, plots;
# not part of the installed library). A driver whose solver modules are off
# (LIBOPT_WITH_<MODULE>=OFF) is skipped with a STATUS message.

# libopt_add_driver(<name> SOURCES ... LIBS ...): the driver executable,
# installed to bin/ with the examples (its plot script goes to share/libopt,
# see driver/CMakeLists.txt).
function(libopt_add_driver name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  if(LIBOPT_BUILD_EXAMPLES)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()

foreach(driver lqr_design stage_mass orbit_raising vls_ascent vls_sweep sounding_rocket)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt")
    add_subdirectory(${driver})
  endif()
endforeach()
