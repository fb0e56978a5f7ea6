#pragma once
// Fortran prototype of the SLICOT routine used here (Debian's libslicot-dev
// ships the library only). gfortran passes the length of every CHARACTER
// argument as a trailing hidden size_t; LOGICAL is a 4-byte int.

#include <cstddef>

extern "C" {

// SB02MD: CARE/DARE by the Schur vector method. On exit Q holds X, WR/WI the
// eigenvalues of the ordered Schur form (the first N: the closed loop).
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g,
             const int* ldg, double* q, const int* ldq, double* rcond, double* wr,
             double* wi, double* s, const int* lds, double* u, const int* ldu, int* iwork,
             double* dwork, const int* ldwork, int* bwork, int* info, std::size_t dico_len,
             std::size_t hinv_len, std::size_t uplo_len, std::size_t scal_len,
             std::size_t sort_len);

}  // extern "C"
