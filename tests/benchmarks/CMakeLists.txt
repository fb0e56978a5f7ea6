# Smoke test only: the harness runs on its tiny configuration. Timings are
# never asserted.
add_test(NAME libopt_bench_quick
  COMMAND libopt_bench --quick --repeat 1 --threads 1,2 --output ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
set_tests_properties(libopt_bench_quick PROPERTIES TIMEOUT 600)
