# libopt::core — the generic multi-phase optimal-control layer. Depends on Eigen only.
add_library(libopt_core
  src/status.cc
  src/autodiff_support.cc
  src/ocp.cc
  src/scaling.cc
  src/mpbvp.cc
  src/indirect.cc
  src/indirect_control.cc
  src/indirect_trajectory.cc
  src/derivative_check.cc
  src/relaxation.cc
  src/guess.cc
  src/arc_structure.cc
  src/multi_arc.cc
  src/indirect_guess.cc
  src/control_rate.cc
  src/freed_memory.cc
)
add_library(libopt::core ALIAS libopt_core)
set_target_properties(libopt_core PROPERTIES EXPORT_NAME core OUTPUT_NAME libopt_core)
target_include_directories(libopt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(libopt_core PUBLIC Eigen3::Eigen)
target_compile_features(libopt_core PUBLIC cxx_std_17)
install(TARGETS libopt_core EXPORT liboptTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
