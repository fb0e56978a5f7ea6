# libopt::newton — damped Newton on large sparse systems, factorised with
# SuiteSparse (UMFPACK or KLU). Shared by the collocation and shooting back-ends.
libopt_add_module(newton
  SOURCES src/sparse_lu.cc src/block_sparse_matrix.cc src/condensed_lu.cc src/newton.cc
  PUBLIC_LIBS libopt::parallel
  PRIVATE_LIBS SuiteSparse::UMFPACK SuiteSparse::KLU)
