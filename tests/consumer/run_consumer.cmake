# Script mode.
#  MODE=install: installs BUILD_DIR into a fresh PREFIX.
#  MODE=build:   configures PROJECT_DIR against PREFIX in a fresh WORK_DIR,
#                builds it and runs its program `consumer`. DISABLE_PACKAGES
#                (comma-separated) are made unfindable for that configure,
#                and the project is told so (-DLIBOPT_EXPECT_ONLY_EIGEN=ON).
#  MODE=driver:  checks that the DRIVERS (comma-separated) are installed in
#                PREFIX/bin, runs the installed stage_mass into WORK_DIR and
#                checks that it found its plot script.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}")
  return()
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
if(MODE STREQUAL "driver")
  string(REPLACE "," ";" DRIVERS "${DRIVERS}")
  foreach(d IN LISTS DRIVERS)
    if(NOT EXISTS "${PREFIX}/bin/${d}")
      message(FATAL_ERROR "driver ${d} was built but not installed to ${PREFIX}/bin")
    endif()
  endforeach()
  if(NOT EXISTS "${PREFIX}/share/libopt/plot.py")
    message(FATAL_ERROR "plot script not installed to ${PREFIX}/share/libopt/plot.py")
  endif()
  # The environment must not point the driver at a script.
  unset(ENV{LIBOPT_PLOT_SCRIPT})
  run("${PREFIX}/bin/stage_mass" --output "${WORK_DIR}/out" --quiet)
  file(READ "${WORK_DIR}/out/summary.json" summary)
  string(JSON plots GET "${summary}" plots)
  if(plots MATCHES "plot script not found")
    message(FATAL_ERROR "the installed stage_mass did not find its plot script: ${plots}")
  endif()
  message("installed stage_mass: plots: ${plots}")
  return()
endif()
set(flags "${CXX_FLAGS}")
if(SANITIZE)
  set(flags "${flags} -fsanitize=address,undefined")
endif()
set(extra "")
if(DISABLE_PACKAGES)
  string(REPLACE "," ";" DISABLE_PACKAGES "${DISABLE_PACKAGES}")
  foreach(p IN LISTS DISABLE_PACKAGES)
    list(APPEND extra -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
  endforeach()
  list(APPEND extra -DLIBOPT_EXPECT_ONLY_EIGEN=ON)
endif()
run(${CMAKE_COMMAND} -S "${PROJECT_DIR}" -B "${WORK_DIR}/build"
    -DCMAKE_PREFIX_PATH=${PREFIX} "-DCMAKE_CXX_FLAGS=${flags}" -DCMAKE_BUILD_TYPE=Release ${extra})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build" -j 2)
run("${WORK_DIR}/build/consumer")
