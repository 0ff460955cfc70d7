#!/usr/bin/env bash
# The main job: set-up (packages, configure, build), then the geometry and the theorem
# conditions of the thesis's four-room map with the parameters of section 5.3
# (N = 3, r̄ = 0.5 m, ε = 0, r = 2 m, v = 0.2 m per iteration).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
map=maps/library/four_rooms_15x10.json
build/cli/discoverage info "$map"
echo
build/cli/discoverage bounds "$map" --robots 3 --integration-range 0.5 --epsilon 0 \
  --sensing-range 2 --speed 0.2
