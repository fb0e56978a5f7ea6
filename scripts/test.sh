#!/usr/bin/env bash
# Quick start, second command: installs what is missing, builds the test
# build (ASan + UBSan, -Wall -Wextra -Werror) in build-test/, and runs every test.
#
# The test build is -O2 with line-table debug info only (-g1: file:line in
# sanitizer reports at a fraction of -g's compile and link time; the AD
# instantiations of the 3-D phase alone take ~12 min per file under ASan with -g).
# The micro-benchmarks and the profiling driver are left out: no test runs them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export BUILD_DIR=${BUILD_DIR:-$root/build-test}
start=$(date +%s)
BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" -DLIBOPT_SANITIZE=ON -DLIBOPT_WERROR=ON \
  -DLIBOPT_BUILD_BENCHMARKS=ON -DLIBOPT_BUILD_PROFILING=OFF \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
built=$(date +%s)
echo "test.sh: dependencies and build took $(( built - start )) s"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$BUILD_DIR"
status=0
ctest --output-on-failure -j "${JOBS:-$(nproc)}" "$@" || status=$?
echo "test.sh: tests took $(( $(date +%s) - built )) s"
exit $status
