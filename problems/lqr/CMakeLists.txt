# libopt::lqr — the LQR gain-design problem (docs/lqr-gain-design.md):
# HCW rendezvous models, weights and response metrics; the VLM pitch model,
# its coefficient table, the gain-schedule algebra and the validation
# right-hand sides. Depends on libopt::core only: it never calls a solver.

# The coefficient table is compiled in, so the library needs no data path.
set(LQR_VLM_CSV "${CMAKE_CURRENT_SOURCE_DIR}/data/vlm_first_stage_coefficients.csv")
file(READ "${LQR_VLM_CSV}" LIBOPT_LQR_VLM_CSV)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${LQR_VLM_CSV}")
configure_file(src/vlm_builtin_table.cc.in
               "${CMAKE_CURRENT_BINARY_DIR}/vlm_builtin_table.cc" @ONLY)

libopt_add_module(lqr
  SOURCES
    src/rendezvous.cc
    src/response_metrics.cc
    src/vlm_table.cc
    "${CMAKE_CURRENT_BINARY_DIR}/vlm_builtin_table.cc"
    src/pitch_design.cc
    src/pitch_simulation.cc
    src/finite_horizon.cc)
install(FILES "${LQR_VLM_CSV}" DESTINATION "${CMAKE_INSTALL_DATADIR}/libopt/lqr")
