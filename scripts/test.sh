#!/usr/bin/env bash
# Quick start, second command: installs what is missing, builds the test
# build (ASan + UBSan, -Wall -Wextra -Werror) in build-test/, and runs every test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export BUILD_DIR=${BUILD_DIR:-$root/build-test}
BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" -DLIBOPT_SANITIZE=ON -DLIBOPT_WERROR=ON \
  -DLIBOPT_BUILD_BENCHMARKS=ON
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$BUILD_DIR"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" "$@"
