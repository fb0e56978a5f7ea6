# libopt::riccati — continuous-time LQR through SLICOT's Schur-vector CARE
# solver (SB02MD, Laub's method on the Hamiltonian matrix, as MATLAB's lqr).
# SLICOT ships no header; its Fortran prototype is declared in src/slicot.h.
libopt_add_module(riccati
  SOURCES
    src/riccati.cc
    src/input_checks.cc
  PRIVATE_LIBS ${SLICOT_LIBRARY} LAPACK::LAPACK)
