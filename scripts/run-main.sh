#!/usr/bin/env bash
# Quick start, first command: installs what is missing, builds (Release, in
# build/) and runs the main job with built-in defaults, writing results and
# plots to ./out (or the directory given with --output). Extra arguments go
# to the driver.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
main_job=${LIBOPT_MAIN_JOB:-vls_ascent}
TARGETS=$main_job "$root/scripts/build.sh"
exec "$root/build/examples/$main_job/$main_job" "$@"
