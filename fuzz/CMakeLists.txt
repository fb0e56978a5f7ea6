# libFuzzer harnesses for the drivers' config loader (driver/) and
# each driver's settings parser. A project of its own, not part of the main
# build: it needs clang++ (-fsanitize=fuzzer). scripts/fuzz.sh configures,
# builds and runs it:
#
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz && cmake --build build-fuzz
#
# Every library the harnesses link is built here with the same
# instrumentation (coverage for libFuzzer, AddressSanitizer, UBSan).
cmake_minimum_required(VERSION 3.22)
project(libopt_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzers need clang++ (libFuzzer): configure with CXX=clang++ CC=clang")
endif()

set(LIBOPT_FUZZ_SANITIZERS "address,undefined")
add_compile_options(-fsanitize=fuzzer-no-link,${LIBOPT_FUZZ_SANITIZERS} -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=${LIBOPT_FUZZ_SANITIZERS})

# The toolkit itself, without tests or benchmarks; only what the harnesses
# link is built.
set(LIBOPT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(LIBOPT_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
set(LIBOPT_BUILD_EXAMPLES ON CACHE BOOL "" FORCE)
get_filename_component(LIBOPT_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
add_subdirectory(${LIBOPT_ROOT} libopt EXCLUDE_FROM_ALL)

function(libopt_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

libopt_fuzzer(fuzz_config SOURCES config_fuzzer.cc LIBS libopt_driver)
# vls_ascent's settings.cc alone: its header needs only core and problem headers.
libopt_fuzzer(fuzz_vls_settings
  SOURCES vls_settings_fuzzer.cc ${LIBOPT_ROOT}/examples/vls_ascent/src/settings.cc
  INCLUDES ${LIBOPT_ROOT}/examples/vls_ascent/src
  LIBS libopt::vls libopt_driver)
libopt_fuzzer(fuzz_orbit_settings
  SOURCES orbit_settings_fuzzer.cc ${LIBOPT_ROOT}/examples/orbit_raising/settings.cc
  INCLUDES ${LIBOPT_ROOT}/examples/orbit_raising
  LIBS libopt::orbit_raising libopt_driver)
libopt_fuzzer(fuzz_lqr_settings SOURCES lqr_settings_fuzzer.cc LIBS lqr_design_cases)
libopt_fuzzer(fuzz_stage_mass_settings SOURCES stage_mass_settings_fuzzer.cc LIBS stage_mass_cases)

# Smoke runs (2000 inputs each, about 20 s in all): ctest --test-dir build-fuzz.
# The main build has no such test: it is built with the project's compiler,
# not clang with libFuzzer.
enable_testing()
foreach(name config vls_settings orbit_settings lqr_settings stage_mass_settings)
  file(GLOB seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*")
  string(REPLACE ";" "," seeds "${seeds}")
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus/${name}")
  file(MAKE_DIRECTORY "${corpus}")
  add_test(NAME fuzz_smoke_${name}
           COMMAND fuzz_${name} -runs=2000 -seed_inputs=${seeds} -dict=${CMAKE_CURRENT_SOURCE_DIR}/toml.dict
                   -max_len=4096 -timeout=10 ${corpus})
  set_tests_properties(fuzz_smoke_${name} PROPERTIES TIMEOUT 120)
endforeach()
