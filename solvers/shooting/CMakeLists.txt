# libopt::shooting — multiple shooting for multi-point BVPs: segments
# integrated by SUNDIALS CVODES with forward sensitivities, in parallel on a
# pool of std::threads (libopt::parallel), and a sparse damped Newton solve
# (libopt::newton).
# SUNDIALS headers stay private to this module.
libopt_add_module(shooting
  SOURCES src/shooting.cc src/shooting_system.cc src/segment_integrator.cc src/segment_pool.cc
  PUBLIC_LIBS libopt::newton
  PRIVATE_LIBS libopt::parallel SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
               SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
