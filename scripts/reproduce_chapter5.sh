#!/usr/bin/env bash
# Reproduces the experiments of the thesis's chapter 5 (section 5.4, Tables 5.1/5.2,
# Figures 5.3-5.6) into results/chapter5/ (results/chapter5/README.md):
#   convex_15x10 and four_rooms_15x10, N = 3, r = 2 m, r̄ = 0.5 m, σ = 2 m, θ = 0.5,
#   v = 0.2 m per iteration, random starts; MinDist, centroidal and orientation DisCoverage;
#   discrete time, 1000 runs per strategy and map (results/chapter5/batch_discrete.json), and
#   continuous time, 200 runs per cell (batch_continuous.json); and 10 traced discrete runs
#   per cell for the direction reversals (batch_traced_discrete.json); and MinDist on the
#   grid frontier of the thesis's simulator (frontier_cell 0.2; batch_grid_mindist_discrete.json
#   and batch_grid_octile_mindist_discrete.json, 1000 runs per map each, the same starts as
#   the exact MinDist's); and the fallback at full speed (batch_fallback_full_discrete.json,
#   200 runs per cell); and the thesis's grid measure of the explored fraction
#   (batch_measure_cells_discrete.json, 200 runs per cell).
# Every batch runs as 5 shards into build/chapter5/ with --resume: a killed reproduction
# continues where it stopped; shard K alone (--shards K) is a fifth of the runs of every cell,
# the same replicates in each (k mod 5 = r mod 5), a valid smaller reproduction.
#   scripts/reproduce_chapter5.sh                      # everything (hours on 2 cores)
#   scripts/reproduce_chapter5.sh --discrete-only      # Tables 5.1/5.2 and Figs. 5.3-5.6
#   scripts/reproduce_chapter5.sh --shards 1 --discrete-only   # 200 runs per cell
#   scripts/reproduce_chapter5.sh --jobs 8
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/cli/discoverage
jobs=$(nproc 2>/dev/null || echo 2)
shards="1 2 3 4 5"
modes="discrete continuous"
while (($#)); do
  case "$1" in
    --jobs) jobs=$2; shift ;;
    --shards) shards=$2; shift ;;
    --discrete-only) modes="discrete" ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce_chapter5.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$cli" ] || { echo "reproduce_chapter5.sh: build first (scripts/setup.sh)" >&2; exit 2; }
work=build/chapter5
out=results/chapter5
mkdir -p "$work" "$out"
# The reversal experiment (README "Why four rooms differ"): 10 traced runs per cell.
"$cli" batch "$out/batch_traced_discrete.json" --out "$work/traced.jsonl" --jobs "$jobs" --resume
python3 scripts/chapter5_reversals.py "$work/traced.jsonl" > "$out/reversals_discrete.md"
# The zig-zag of MinDist on the grid frontier (README "MinDist on a grid"): 10 traced runs per
# map and frontier (exact, cells with d_g, cells with octile paths).
"$cli" batch "$out/batch_traced_grid_mindist_discrete.json" --out "$work/traced_grid.jsonl" \
    --jobs "$jobs" --resume
python3 scripts/chapter5_reversals.py "$work/traced_grid.jsonl" > "$out/reversals_grid_mindist_discrete.md"
# MinDist on the grid frontier (README "MinDist on a grid"): exact distances to the cells
# (grid_mindist) and paths on the 8-connected grid (grid_octile_mindist), 5 shards each.
for grid in grid_mindist grid_octile_mindist; do
  grid_parts=()
  for k in $shards; do
    "$cli" batch "$out/batch_${grid}_discrete.json" --out "$work/$grid.$k.jsonl" \
        --shard "$k/5" --jobs "$jobs" --resume
    grid_parts+=("$work/$grid.$k.jsonl")
  done
  "$cli" batch merge "${grid_parts[@]}" --out "$work/$grid.jsonl"
  "$cli" stats "$work/$grid.jsonl" --json > "$out/stats_$grid.json.tmp"
  mv "$out/stats_$grid.json.tmp" "$out/stats_$grid.json"
  "$cli" stats "$work/$grid.jsonl" --svg-dir "$out/plots_$grid" > "$out/stats_$grid.md"
done
# The thesis's grid measure of the explored fraction (README "Cells explored only when
# inside S"): 200 runs per cell from the same starts.
"$cli" batch "$out/batch_measure_cells_discrete.json" --out "$work/measure_cells.jsonl" \
    --jobs "$jobs" --resume
"$cli" stats "$work/measure_cells.jsonl" --json > "$out/stats_measure_cells.json.tmp"
mv "$out/stats_measure_cells.json.tmp" "$out/stats_measure_cells.json"
# The fallback law at full speed (README "The fallback's speed"): 200 runs per cell, the
# starts of the first 200 replicates of the discrete batch.
"$cli" batch "$out/batch_fallback_full_discrete.json" --out "$work/fallback_full.jsonl" \
    --jobs "$jobs" --resume
"$cli" stats "$work/fallback_full.jsonl" --json > "$out/stats_fallback_full.json.tmp"
mv "$out/stats_fallback_full.json.tmp" "$out/stats_fallback_full.json"
for mode in $modes; do
  begin=$(date +%s)
  parts=()
  for k in $shards; do
    "$cli" batch "$out/batch_$mode.json" --out "$work/$mode.$k.jsonl" --shard "$k/5" \
        --jobs "$jobs" --resume
    parts+=("$work/$mode.$k.jsonl")
  done
  "$cli" batch merge "${parts[@]}" --out "$work/$mode.jsonl"
  suffix=$([ "$mode" = discrete ] && echo "" || echo "_$mode")
  "$cli" stats "$work/$mode.jsonl" --json > "$out/stats$suffix.json.tmp"
  mv "$out/stats$suffix.json.tmp" "$out/stats$suffix.json"
  "$cli" stats "$work/$mode.jsonl" --svg-dir "$out/plots_$mode" > "$out/stats_$mode.md"
  python3 scripts/chapter5_tables.py "$out/stats$suffix.json" \
      --title "$mode time, shards $shards of 5" > "$out/tables_$mode.md"
  if [ "$mode" = discrete ]; then
    for grid in grid_mindist grid_octile_mindist; do
      python3 scripts/chapter5_tables.py "$out/stats.json" --override "$out/stats_$grid.json" \
          --override-strategy mindist \
          --title "discrete time, $grid, shards $shards of 5" > "$out/tables_discrete_$grid.md"
    done
    {
      python3 scripts/paired_difference.py "$work/discrete.jsonl" "$work/grid_mindist.jsonl" \
          --b-strategy mindist --label-a "exact frontier" --label-b "0.2 m frontier cells, d_g"
      echo
      python3 scripts/paired_difference.py "$work/discrete.jsonl" "$work/grid_octile_mindist.jsonl" \
          --b-strategy mindist --label-a "exact frontier" --label-b "0.2 m frontier cells, octile grid paths"
      echo
      python3 scripts/paired_difference.py "$work/discrete.jsonl" "$work/fallback_full.jsonl" \
          --label-a "fallback saturated (5.2.2)" --label-b "fallback at full speed"
      echo
      python3 scripts/paired_difference.py "$work/discrete.jsonl" "$work/measure_cells.jsonl" \
          --label-a "explored fraction |S|/|Q|" --label-b "cells of 0.2 m inside S"
    } > "$out/paired_discrete.md"
  fi
  echo "reproduce_chapter5: $mode: $(wc -l < "$work/$mode.jsonl") runs, $(( $(date +%s) - begin )) s wall"
done
