# vls_sweep: the 3-D VLS ascent over a grid of target altitude x inclination,
# warm-started along a fixed tree; MPI when found (optional: without it the
# driver runs on one process). LIBOPT_WITH_MPI=OFF builds it without MPI.
libopt_require("driver vls_sweep" vls_ascent_lib)
option(LIBOPT_WITH_MPI "vls_sweep on MPI ranks (needs an MPI C++ library)" ON)
add_library(vls_sweep_lib STATIC
  src/grid.cc
  src/point.cc
  src/ledger.cc
  src/schedule.cc
  src/sweep_output.cc)
target_include_directories(vls_sweep_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(vls_sweep_lib PUBLIC vls_ascent_lib Threads::Threads)
# The margin-map script: next to the executable in the build tree, under
# share/libopt when installed (found relative to bin/).
configure_file(plot_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/plot_sweep.py COPYONLY)
file(RELATIVE_PATH sweep_plot_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/libopt/plot_sweep.py")
target_compile_definitions(vls_sweep_lib PRIVATE VLS_SWEEP_PLOT_FROM_BINDIR="${sweep_plot_from_bindir}")
if(LIBOPT_BUILD_EXAMPLES)
  install(FILES plot_sweep.py DESTINATION "${CMAKE_INSTALL_DATADIR}/libopt")
endif()

if(LIBOPT_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_sources(vls_sweep_lib PRIVATE src/schedule_mpi.cc)
  target_compile_definitions(vls_sweep_lib PUBLIC LIBOPT_SWEEP_MPI)
  target_link_libraries(vls_sweep_lib PUBLIC MPI::MPI_CXX)
  message(STATUS "vls_sweep: with MPI (${MPI_CXX_LIBRARIES})")
  # For the tests (tests/examples/vls_sweep): the launcher that goes with it.
  set_property(GLOBAL PROPERTY VLS_SWEEP_MPIEXEC "${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "vls_sweep: without MPI (one process); install libopenmpi-dev for MPI runs")
endif()
# MPI first on the link line as well: libmpi then precedes the sequential
# MUMPS and its MPI stubs in the search order (main.cc, schedule.h).
if(MPI_CXX_FOUND)
  libopt_add_driver(vls_sweep SOURCES main.cc LIBS MPI::MPI_CXX vls_sweep_lib)
else()
  libopt_add_driver(vls_sweep SOURCES main.cc LIBS vls_sweep_lib)
endif()
