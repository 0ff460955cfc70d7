#!/usr/bin/env bash
# Installs the Debian packages the engine needs (only those missing), then configures
# and builds everything in build/. Safe to run again: it does only what is left to do.
#   scripts/setup.sh            # Release build with tests and benchmarks
#   DCV_WERROR=ON scripts/setup.sh   # warnings as errors (CI)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libcgal-dev libboost-dev libgmp-dev libmpfr-dev
          libpolyclipping-dev pkg-config libsundials-dev nlohmann-json3-dev libgtest-dev libcli11-dev libbenchmark-dev
          libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The schema test (scripts/validate_json_schemas.py) needs Python's jsonschema: Debian's
# python3-jsonschema unless the module is already there (e.g. from pip).
python3 -c 'import jsonschema' 2>/dev/null || missing+=(python3 python3-jsonschema)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDCV_WARNINGS_AS_ERRORS="${DCV_WERROR:-OFF}" >/dev/null
cmake --build build -j "$jobs"
