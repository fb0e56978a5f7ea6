# libopt::continuation — homotopy with automatic step control over any MPBVP corrector.
libopt_add_module(continuation SOURCES src/continuation.cc)
