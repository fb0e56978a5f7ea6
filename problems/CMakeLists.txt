# Problem definitions. Each depends on libopt::core only (never on a solver),
# so they are always built.
include(LiboptModule)
foreach(module lqr stage_mass orbit_raising vls sounding_rocket)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
