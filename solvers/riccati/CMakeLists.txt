# libopt::riccati — continuous-time LQR through SLICOT's CARE solver SB02OD
# (ordered generalized Schur form of the extended Hamiltonian pencil).
# SLICOT ships no header; its Fortran prototype is declared in src/slicot.h.
# SLICOT::SLICOT (cmake/FindSLICOT.cmake) brings LAPACK and BLAS.
libopt_add_module(riccati
  SOURCES
    src/riccati.cc
    src/input_checks.cc
  PRIVATE_LIBS SLICOT::SLICOT)
