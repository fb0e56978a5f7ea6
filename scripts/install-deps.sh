#!/usr/bin/env bash
# Installs the Debian 12 packages libopt builds against. Idempotent: does
# nothing (and needs no network) when everything is already installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libsuitesparse-dev
  libsundials-dev libslicot-dev liblapack-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev catch2 libbenchmark-dev
  python3 python3-matplotlib python3-scipy  # scipy: the benchmark's SciPy baseline
  libopenmpi-dev openmpi-bin   # vls_sweep on MPI ranks (optional: it builds without)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
