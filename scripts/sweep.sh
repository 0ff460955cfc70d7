#!/usr/bin/env bash
# Seeded sweep of short exploration runs; prints one line per run and a status tally.
#   scripts/sweep.sh [--bin PATH] [--seeds N] [--time discrete|continuous] [--t-max T] MAP...
# Every run uses 3 robots, r = 2, r̄ = 0.5, σ = 2, v = 0.2 and each strategy of the list
# STRATEGIES (default "centroidal mindist orientation"). A run that ends solver_failure is a
# defect of the engine: its command line is printed so it can be replayed.
set -euo pipefail
bin=build/cli/discoverage seeds=50 time=discrete tmax=1000 extra=()
while (($#)); do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --t-max) tmax=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) break ;;
  esac
done
maps=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A tally
for map in "${maps[@]}"; do
  for strategy in ${STRATEGIES:-centroidal mindist orientation}; do
    for ((seed = 1; seed <= seeds; ++seed)); do
      cmd=("$bin" run --map "$map" --strategy "$strategy" --robots 3 --seed "$seed"
           --sensing-range 2 --integration-range "${RBAR:-0.5}" --sigma 2 --speed 0.2
           --epsilon "${EPSILON:-0}" --time "$time" --t-max "$tmax" --out "$out/trace.json")
      rc=0
      output=$("${cmd[@]}" 2>&1) || rc=$?
      line=$(grep '^status' <<<"$output" || true)
      status=$(awk '{print $2}' <<<"$line" | tr -d ,)
      if [ -z "$status" ]; then  # no status line: an error (exit 1 internal, 2 bad input)
        status="exit_$rc"
        line=$(tail -1 <<<"$output")
      fi
      tally[$status]=$(( ${tally[$status]:-0} + 1 ))
      echo "$(basename "$map") $strategy seed $seed: $line"
      case "$status" in solver_failure | exit_*) echo "  replay: ${cmd[*]}" ;; esac
    done
  done
done
echo "tally:"; for k in "${!tally[@]}"; do echo "  $k ${tally[$k]}"; done
