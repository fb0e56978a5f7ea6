# libopt_add_module(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Creates library target libopt_<name>, alias libopt::<name>, with public
# headers in <module>/include, installed and exported in liboptTargets as
# component <name> of the libopt package. Link third-party libraries through
# their imported targets only (never a library path): the package config
# derives each component's dependencies from these link lists
# (cmake/LiboptPackage.cmake).
function(libopt_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(libopt_${name} ${ARG_SOURCES})
  add_library(libopt::${name} ALIAS libopt_${name})
  set_target_properties(libopt_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(libopt_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(libopt_${name} PUBLIC libopt::core ${ARG_PUBLIC_LIBS}
                                        PRIVATE ${ARG_PRIVATE_LIBS})
  install(TARGETS libopt_${name} EXPORT liboptTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY LIBOPT_COMPONENTS ${name})
endfunction()
