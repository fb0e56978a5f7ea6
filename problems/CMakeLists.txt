# Problem definitions. Each depends on libopt::core only (never on a solver).
include(LiboptModule)
foreach(module lqr stage_mass orbit_raising vls)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST LIBOPT_EXCLUDE_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
