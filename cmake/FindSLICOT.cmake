# FindSLICOT
# ----------
# SLICOT (Debian 12: libslicot-dev) ships a Fortran library and neither
# headers nor a CMake package. This module finds the library and creates
#   SLICOT::SLICOT
# linking LAPACK::LAPACK (SLICOT is built on LAPACK and BLAS; a static
# libslicot.a needs them on the link line). Callers declare the Fortran
# prototypes they use themselves. Installed with the libopt package, which
# finds it for libopt::riccati: the exported target then names SLICOT::SLICOT,
# not this machine's library path.
include(FindPackageHandleStandardArgs)
find_library(SLICOT_LIBRARY NAMES slicot)
mark_as_advanced(SLICOT_LIBRARY)
if(SLICOT_FIND_QUIETLY)
  find_package(LAPACK QUIET)
else()
  find_package(LAPACK)
endif()
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY LAPACK_FOUND)
if(SLICOT_FOUND AND NOT TARGET SLICOT::SLICOT)
  add_library(SLICOT::SLICOT UNKNOWN IMPORTED)
  set_target_properties(SLICOT::SLICOT PROPERTIES
    IMPORTED_LOCATION "${SLICOT_LIBRARY}"
    INTERFACE_LINK_LIBRARIES LAPACK::LAPACK)
endif()
