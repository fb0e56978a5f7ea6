# Solver back-ends and adapters to external numerical libraries. Each module
# is its own target (libopt::<module>) that depends on libopt::core; no
# external library's headers leak into another module's public headers.
# Which modules are built (LIBOPT_MODULES, in this order: parallel riccati
# simulation nlopt newton collocation shooting continuation direct solve) is decided in
# cmake/LiboptModules.cmake from the LIBOPT_WITH_<MODULE> options; a module
# can test `if(TARGET libopt::<other>)` for the modules before it.
include(LiboptModule)
foreach(module IN LISTS LIBOPT_MODULES)
  add_subdirectory(${module})
endforeach()
