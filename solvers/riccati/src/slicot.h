#pragma once
// Fortran prototype of the SLICOT routine used here (Debian's libslicot-dev
// ships the library only). gfortran passes the length of every CHARACTER
// argument as a trailing hidden size_t; LOGICAL is a 4-byte int.

#include <cstddef>

extern "C" {

// SB02OD: CARE/DARE by the method of deflating subspaces (van Dooren) on the
// extended Hamiltonian pencil built from A, B, Q, R, L — R is never inverted.
// On exit X holds the solution and ALFAR/ALFAI/BETA the generalized
// eigenvalues, the first N being the closed-loop spectrum.
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const int* n, const int* m, const int* p,
             double* a, const int* lda, double* b, const int* ldb, double* q, const int* ldq,
             double* r, const int* ldr, double* l, const int* ldl, double* rcond, double* x,
             const int* ldx, double* alfar, double* alfai, double* beta, double* s,
             const int* lds, double* t, const int* ldt, double* u, const int* ldu,
             const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork,
             int* info, std::size_t dico_len, std::size_t jobb_len, std::size_t fact_len,
             std::size_t uplo_len, std::size_t jobl_len, std::size_t sort_len);

}  // extern "C"
