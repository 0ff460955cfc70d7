#!/usr/bin/env bash
# The main job: set-up (packages, configure, build), the theorem conditions of the thesis's
# four-room map for the parameters of section 5.3, then the exploration itself — three robots,
# centroidal search-based DisCoverage (4.22)/(4.23), continuous time (CVODE), r = 2 m,
# r̄ = 0.5 m, σ = 2 m, v = 0.2 m/s — writing a trace and a picture to results/main_job/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
map=maps/library/four_rooms_15x10.json
build/cli/discoverage bounds "$map" --robots 3 --integration-range 0.5 --epsilon 0 \
  --sensing-range 2 --speed 0.2
echo
mkdir -p results/main_job
build/cli/discoverage run --config results/main_job/run.json
