# Solver back-ends and adapters to external numerical libraries. Each module
# is its own target (libopt::<module>) that depends on libopt::core; no
# external library's headers leak into another module's public headers.
include(LiboptModule)
foreach(module riccati simulation nlopt newton collocation shooting continuation direct solve)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST LIBOPT_EXCLUDE_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
