#!/usr/bin/env bash
# Builds the libFuzzer harnesses in fuzz/ with clang (ASan + UBSan) and runs
# each one, then prints executions and crashes per fuzzer.
#
#   scripts/fuzz.sh            # 1000000 runs each
#   scripts/fuzz.sh 200000     # that many runs each
#   scripts/fuzz.sh 60s        # that many seconds each
#
# A smoke run of 2000 inputs per fuzzer: ctest --test-dir build-fuzz (after a
# build). Build in build-fuzz/ (FUZZ_BUILD_DIR to change), corpora in
# build-fuzz/corpus/NAME (seeded from fuzz/corpus/NAME), crash inputs in
# build-fuzz/artifacts/. Exit status 1 if any fuzzer found a crash.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
budget="${1:-1000000}"
case "$budget" in
  *s) limit=(-max_total_time="${budget%s}" -runs=-1) ;;
  ''|*[!0-9]*) echo "usage: $0 [RUNS | SECONDSs]" >&2; exit 2 ;;
  *) limit=(-runs="$budget") ;;
esac
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is needed (apt-get install clang)" >&2; exit 2; }

fuzzers=(fuzz_config fuzz_vls_settings fuzz_orbit_settings fuzz_lqr_settings fuzz_stage_mass_settings)
CC=clang CXX=clang++ cmake -S "$root/fuzz" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"${FUZZ_JOBS:-2}" --target "${fuzzers[@]}"

mkdir -p "$build/artifacts"
failed=0
summary=()
for f in "${fuzzers[@]}"; do
  seeds="$root/fuzz/corpus/${f#fuzz_}"
  corpus="$build/corpus/$f"
  mkdir -p "$corpus"
  if [ -d "$seeds" ]; then cp -n "$seeds"/* "$corpus"/ 2>/dev/null || true; fi
  log="$build/$f.log"
  echo "== $f (${limit[*]})"
  set +e
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$build/$f" "${limit[@]}" -dict="$root/fuzz/toml.dict" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$f-" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  crashes=$(find "$build/artifacts" -name "$f-*" | wc -l)
  if [ "$rc" -ne 0 ]; then failed=1; fi
  summary+=("$f: ${runs:-?} executions, exit $rc, $crashes crash/timeout/leak input(s)")
  tail -n 3 "$log"
done
echo
printf '%s\n' "${summary[@]}"
exit $failed
