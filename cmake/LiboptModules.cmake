# The optional solver modules of libopt, which of them are built, and the
# third-party packages they need. Included by the top CMakeLists.txt before
# any subdirectory; the one mechanism to leave back-ends out of a build.
#
#   -DLIBOPT_WITH_<MODULE>=OFF   e.g. -DLIBOPT_WITH_DIRECT=OFF -DLIBOPT_WITH_SOLVE=OFF
#
# Sets LIBOPT_MODULES (the solver modules built, in build order) and finds,
# at the top level, exactly the packages of libopt::core and of those
# modules. A module whose folder has no CMakeLists.txt (e.g. solvers/solve
# while it is being written), or that needs a module which is off, is
# skipped with a STATUS message. Problems (problems/) depend on
# libopt::core only and are always built.

# Build order: a module may link only modules listed before it.
set(LIBOPT_SOLVER_MODULES
  parallel riccati simulation nlopt newton collocation shooting continuation direct solve)

set(_libopt_about_parallel "std::thread pool for parallel evaluation")
set(_libopt_about_riccati "continuous-time LQR through SLICOT SB02OD")
set(_libopt_about_simulation "ODE integration through SUNDIALS CVODES")
set(_libopt_about_nlopt "small constrained NLPs through NLopt")
set(_libopt_about_newton "sparse damped Newton, SuiteSparse KLU/UMFPACK")
set(_libopt_about_collocation "bvp4c-class collocation for MPBVPs")
set(_libopt_about_shooting "multiple shooting, CVODES sensitivities, std::thread pool")
set(_libopt_about_continuation "homotopy over any MPBVP corrector")
set(_libopt_about_direct "Hermite-Simpson direct transcription through Ipopt")
set(_libopt_about_solve "one-call strategy over the back-ends that are built")

# libopt modules a module cannot be built without. (solve uses direct,
# collocation, shooting, continuation and simulation when they are built
# and skips the others, so it needs none of them.)
set(_libopt_needs_newton parallel)
set(_libopt_needs_collocation newton parallel)
set(_libopt_needs_shooting newton parallel)
set(_libopt_needs_direct parallel)

# Third-party packages each module links, publicly or privately: the
# libraries are static, so a consumer links the private ones too.
set(_libopt_packages_core Eigen3)
set(_libopt_packages_riccati SLICOT)
set(_libopt_packages_simulation SUNDIALS)
set(_libopt_packages_nlopt NLopt)
set(_libopt_packages_newton SuiteSparse)
set(_libopt_packages_parallel Threads)
set(_libopt_packages_shooting SUNDIALS)
set(_libopt_packages_direct Ipopt)
set(_libopt_packages_solve nlohmann_json)

# How each package is found, here and by the installed package config
# (FindSuiteSparse, FindIpopt and FindSLICOT are in this folder and are
# installed with the package; the others ship their own CMake configs).
set(LIBOPT_PACKAGE_ARGS_Eigen3 3.3 NO_MODULE)
set(LIBOPT_PACKAGE_ARGS_SLICOT "")
set(LIBOPT_PACKAGE_ARGS_SUNDIALS COMPONENTS cvodes nvecserial sunlinsoldense sunmatrixdense)
set(LIBOPT_PACKAGE_ARGS_NLopt "")
set(LIBOPT_PACKAGE_ARGS_SuiteSparse COMPONENTS UMFPACK KLU)
set(LIBOPT_PACKAGE_ARGS_Threads "")
set(LIBOPT_PACKAGE_ARGS_Ipopt "")
set(LIBOPT_PACKAGE_ARGS_nlohmann_json 3)

set(LIBOPT_MODULES "")
set(_libopt_packages ${_libopt_packages_core})
foreach(_m IN LISTS LIBOPT_SOLVER_MODULES)
  string(TOUPPER "${_m}" _M)
  option(LIBOPT_WITH_${_M} "Build libopt::${_m} (${_libopt_about_${_m}})" ON)
  if(NOT LIBOPT_WITH_${_M})
    message(STATUS "libopt: ${_m} off (LIBOPT_WITH_${_M}=OFF)")
    continue()
  endif()
  if(NOT EXISTS "${PROJECT_SOURCE_DIR}/solvers/${_m}/CMakeLists.txt")
    message(STATUS "libopt: ${_m} not built: solvers/${_m} has no CMakeLists.txt")
    continue()
  endif()
  set(_missing "")
  foreach(_d IN LISTS _libopt_needs_${_m})
    if(NOT _d IN_LIST LIBOPT_MODULES)
      list(APPEND _missing ${_d})
    endif()
  endforeach()
  if(_missing)
    message(STATUS "libopt: ${_m} not built: it needs ${_missing}, which is off")
    continue()
  endif()
  list(APPEND LIBOPT_MODULES ${_m})
  list(APPEND _libopt_packages ${_libopt_packages_${_m}})
endforeach()
list(REMOVE_DUPLICATES _libopt_packages)
message(STATUS "libopt: solver modules built: ${LIBOPT_MODULES}")

# Top-level finds (inline, not in a function, so that the packages'
# variables and imported targets are visible to every subdirectory).
foreach(_p IN LISTS _libopt_packages)
  find_package(${_p} ${LIBOPT_PACKAGE_ARGS_${_p}} REQUIRED)
endforeach()
unset(_m)
unset(_M)
unset(_d)
unset(_p)
unset(_missing)

# libopt_require(<what> <target>...)
# In a directory's CMakeLists.txt: when one of the targets (libopt::<module>
# or a driver's library) is not part of this build, prints a STATUS message
# naming what to switch on and skips the rest of the file. A macro, so that
# its return() leaves the calling file.
macro(libopt_require what)
  set(_libopt_absent "")
  foreach(_libopt_t ${ARGN})
    if(NOT TARGET ${_libopt_t})
      if(_libopt_t MATCHES "^libopt::(.+)$")
        string(TOUPPER "${CMAKE_MATCH_1}" _libopt_T)
        list(APPEND _libopt_absent "${_libopt_t} (LIBOPT_WITH_${_libopt_T})")
      else()
        list(APPEND _libopt_absent "${_libopt_t}")
      endif()
    endif()
  endforeach()
  if(_libopt_absent)
    list(JOIN _libopt_absent ", " _libopt_absent)
    message(STATUS "libopt: ${what} skipped: needs ${_libopt_absent}")
    return()
  endif()
endmacro()
