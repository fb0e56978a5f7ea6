# libopt::collocation — bvp4c-class collocation for multi-point BVPs.
libopt_add_module(collocation
  SOURCES src/collocation.cc src/simpson_pass.cc src/stage_pass.cc src/collocation_system.cc src/hermite.cc src/lobatto.cc src/stage_system.cc src/point_values.cc
  PUBLIC_LIBS libopt::newton libopt::parallel)
