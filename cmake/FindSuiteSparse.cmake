# FindSuiteSparse
# ---------------
# Debian 12's SuiteSparse 5.12 ships no CMake package, so this module finds
# the requested components' headers and libraries and creates imported targets
#   SuiteSparse::<COMPONENT>  (e.g. SuiteSparse::UMFPACK, SuiteSparse::KLU)
# plus SuiteSparse::config.  Components: UMFPACK KLU CHOLMOD AMD COLAMD BTF.
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h
          PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_config_LIBRARY NAMES suitesparseconfig)

set(_ss_deps_UMFPACK AMD CHOLMOD)
set(_ss_deps_KLU AMD COLAMD BTF)
set(_ss_deps_CHOLMOD AMD COLAMD)
set(_ss_header_UMFPACK umfpack.h)
set(_ss_header_KLU klu.h)
set(_ss_header_CHOLMOD cholmod.h)
set(_ss_header_AMD amd.h)
set(_ss_header_COLAMD colamd.h)
set(_ss_header_BTF btf.h)

set(_ss_components ${SuiteSparse_FIND_COMPONENTS})
foreach(_c IN LISTS SuiteSparse_FIND_COMPONENTS)
  list(APPEND _ss_components ${_ss_deps_${_c}})
endforeach()
list(REMOVE_DUPLICATES _ss_components)

set(_ss_required_vars SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
foreach(_c IN LISTS _ss_components)
  string(TOLOWER "${_c}" _lc)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_lc})
  if(SuiteSparse_${_c}_LIBRARY AND SuiteSparse_INCLUDE_DIR
     AND EXISTS "${SuiteSparse_INCLUDE_DIR}/${_ss_header_${_c}}")
    set(SuiteSparse_${_c}_FOUND TRUE)
  else()
    set(SuiteSparse_${_c}_FOUND FALSE)
  endif()
  mark_as_advanced(SuiteSparse_${_c}_LIBRARY)
endforeach()

find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS ${_ss_required_vars}
  HANDLE_COMPONENTS)

if(SuiteSparse_FOUND)
  if(NOT TARGET SuiteSparse::config)
    add_library(SuiteSparse::config UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::config PROPERTIES
      IMPORTED_LOCATION "${SuiteSparse_config_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  endif()
  foreach(_c IN LISTS _ss_components)
    if(SuiteSparse_${_c}_FOUND AND NOT TARGET SuiteSparse::${_c})
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set(_links SuiteSparse::config)
      foreach(_d IN LISTS _ss_deps_${_c})
        list(APPEND _links SuiteSparse::${_d})
      endforeach()
      set_target_properties(SuiteSparse::${_c} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_links}")
    endif()
  endforeach()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
