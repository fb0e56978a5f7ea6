# Command-line drivers. `common/` is the shared driver support (CLI options,
# TOML config checking, atomic output files, JSON/CSV, plots); it is not part
# of the installed library.
add_subdirectory(common)
foreach(driver lqr_design stage_mass orbit_raising vls_ascent)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt" AND NOT driver IN_LIST LIBOPT_EXCLUDE_MODULES)
    add_subdirectory(${driver})
  endif()
endforeach()
