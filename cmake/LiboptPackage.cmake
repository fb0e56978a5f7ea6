# Installs the exported CMake package `libopt` (find_package(libopt) +
# libopt::core, libopt::collocation, ...), with the Find module it needs.
include(CMakePackageConfigHelpers)
set(LIBOPT_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/libopt")
install(EXPORT liboptTargets NAMESPACE libopt:: DESTINATION "${LIBOPT_CMAKE_DIR}")
configure_package_config_file(cmake/liboptConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/liboptConfig.cmake"
  INSTALL_DESTINATION "${LIBOPT_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/liboptConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/liboptConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/liboptConfigVersion.cmake"
              cmake/FindSuiteSparse.cmake
        DESTINATION "${LIBOPT_CMAKE_DIR}")
