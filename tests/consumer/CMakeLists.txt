# Proves the installed CMake package works for out-of-tree consumers: this
# build is installed once to a scratch prefix (fixture consumer_install),
# then each consumer project is configured, built and run against it.
#  - consumer_package:   project/, find_package(libopt) with every component,
#                        solves the orbit transfer by collocation, and a
#                        problem of its own with libopt::solve and no guess.
#  - consumer_core_only: project_core/, find_package(libopt COMPONENTS core
#                        orbit_raising) with every dependency but Eigen made
#                        unfindable (CMAKE_DISABLE_FIND_PACKAGE_<X>): a
#                        consumer of libopt::core needs Eigen only.
set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(consumer_common
  -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DPREFIX=${consumer_prefix}
  -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
  -DSANITIZE=${LIBOPT_SANITIZE})

add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND} ${consumer_common} -DMODE=install
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_install PROPERTIES TIMEOUT 300 FIXTURES_SETUP libopt_installed)

if(TARGET libopt::collocation AND TARGET libopt::solve)
  add_test(NAME consumer_package
    COMMAND ${CMAKE_COMMAND} ${consumer_common} -DMODE=build
      -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work-package
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(consumer_package PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED libopt_installed)
else()
  message(STATUS "libopt: consumer_package test skipped: needs libopt::collocation (LIBOPT_WITH_COLLOCATION)")
endif()

# Every package any component may need, except Eigen, plus what those
# packages' own finds would use.
set(not_eigen "")
get_cmake_property(all_variables VARIABLES)
foreach(v IN LISTS all_variables)
  if(v MATCHES "^LIBOPT_PACKAGE_ARGS_(.+)$" AND NOT CMAKE_MATCH_1 STREQUAL "Eigen3")
    list(APPEND not_eigen ${CMAKE_MATCH_1})
  endif()
endforeach()
list(APPEND not_eigen LAPACK BLAS PkgConfig)
string(REPLACE ";" "," not_eigen "${not_eigen}")
add_test(NAME consumer_core_only
  COMMAND ${CMAKE_COMMAND} ${consumer_common} -DMODE=build
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project_core
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work-core
    -DDISABLE_PACKAGES=${not_eigen}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_core_only PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED libopt_installed)

# The installed drivers: every driver built is in bin/, and an installed
# driver finds its installed plot script (share/libopt/plot.py, looked up
# relative to the executable) — it reports "plot script not found" otherwise,
# whether or not matplotlib is present.
if(LIBOPT_BUILD_EXAMPLES AND TARGET stage_mass)
  set(drivers_built "")
  foreach(d lqr_design stage_mass orbit_raising vls_ascent)
    if(TARGET ${d})
      list(APPEND drivers_built ${d})
    endif()
  endforeach()
  string(REPLACE ";" "," drivers_built "${drivers_built}")
  add_test(NAME consumer_installed_driver
    COMMAND ${CMAKE_COMMAND} ${consumer_common} -DMODE=driver
      -DDRIVERS=${drivers_built}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work-driver
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(consumer_installed_driver PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED libopt_installed)
endif()
