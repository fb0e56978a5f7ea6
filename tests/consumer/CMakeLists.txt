# Proves the installed CMake package works for an out-of-tree consumer:
# install this build to a scratch prefix, then configure, build and run a
# tiny project that uses find_package(libopt) and libopt:: targets.
add_test(NAME consumer_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
    -DSANITIZE=${LIBOPT_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_package PROPERTIES TIMEOUT 900)
