#!/usr/bin/env bash
# Mean time to 90 % and 100 % explored over seeded discrete runs, per strategy — the
# physics check of a speed change (docs/performance.md): the figures of two versions must
# agree within 10 %.
#   scripts/seed_statistics.sh [-n SEEDS] [--map MAP] BIN [BIN...]
# Each run: 3 robots from the seed's random starts, r = 2, r̄ = 0.5, σ = 2, v = 0.2, ε = 0,
# discrete time, t_max 1000. Prints one line per binary and strategy: runs explored, mean
# t90, mean t100 (over the explored runs), and the CPU time of the batch.
set -euo pipefail
seeds=20 map=maps/library/four_rooms_15x10.json
while (($#)); do
  case "$1" in
    -n) seeds=$2; shift 2 ;;
    --map) map=$2; shift 2 ;;
    *) break ;;
  esac
done
(($# >= 1)) || { echo "usage: $0 [-n SEEDS] [--map MAP] BIN [BIN...]" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for bin in "$@"; do
  for strategy in centroidal mindist orientation; do
    start=$(date +%s.%N)
    for ((seed = 1; seed <= seeds; ++seed)); do
      "$bin" run --map "$map" --strategy "$strategy" --robots 3 --seed "$seed" \
        --sensing-range 2 --integration-range 0.5 --sigma 2 --speed 0.2 --epsilon 0 \
        --time discrete --t-max 1000 --out "$out/$seed.json" --svg "$out/$seed.svg" >/dev/null
    done
    end=$(date +%s.%N)
    python3 - "$out" "$seeds" "$bin" "$strategy" "$start" "$end" <<'PY'
import json, sys
out, seeds, binary, strategy, t0, t1 = sys.argv[1], int(sys.argv[2]), *sys.argv[3:5], float(sys.argv[5]), float(sys.argv[6])
t90, t100, explored = [], [], 0
for seed in range(1, seeds + 1):
    t = json.load(open(f"{out}/{seed}.json"))
    if t["status"] == "explored":
        explored += 1
        t90.append(t["milestones"]["0.9"]); t100.append(t["milestones"]["1.0"])
mean = lambda v: sum(v) / len(v) if v else float("nan")
print(f"{binary} {strategy}: explored {explored}/{seeds}, mean t90 {mean(t90):.2f}, "
      f"mean t100 {mean(t100):.2f}, wall {t1 - t0:.1f} s")
PY
  done
done
