# Smoke test only: the harness runs on its tiny configuration and writes its
# files with every documented key. Timings are never asserted.
libopt_require("benchmark smoke test" libopt_bench)
set(bench_quick_dir ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)

# A fresh directory, so the check never reads an earlier run's files.
add_test(NAME libopt_bench_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${bench_quick_dir})
set_tests_properties(libopt_bench_quick_clean PROPERTIES FIXTURES_SETUP libopt_bench_clean)

add_test(NAME libopt_bench_quick
  COMMAND libopt_bench --quick --repeat 1 --threads 1,2 --output ${bench_quick_dir})
set_tests_properties(libopt_bench_quick PROPERTIES TIMEOUT 600
  FIXTURES_REQUIRED libopt_bench_clean FIXTURES_SETUP libopt_bench_results)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME libopt_bench_quick_results
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_results.py ${bench_quick_dir}
            orbit_transfer lqr_steady_state stage_mass_tewari_8_6)
  set_tests_properties(libopt_bench_quick_results PROPERTIES TIMEOUT 60
    FIXTURES_REQUIRED libopt_bench_results)
else()
  message(WARNING "python3 not found: libopt_bench_quick_results (the check of the harness's files) is not registered")
endif()
