#!/usr/bin/env bash
# Reproduces the experiments of the thesis's chapter 5 (section 5.4, Tables 5.1/5.2,
# Figures 5.3-5.6) into results/chapter5/ (results/chapter5/README.md):
#   convex_15x10 and four_rooms_15x10, N = 3, r = 2 m, r̄ = 0.5 m, σ = 2 m, θ = 0.5,
#   v = 0.2 m per iteration, random starts; MinDist, centroidal and orientation DisCoverage;
#   discrete time, 1000 runs per strategy and map (results/chapter5/batch_discrete.json), and
#   continuous time, 200 runs per cell (batch_continuous.json); and 10 traced discrete runs
#   per cell for the direction reversals (batch_traced_discrete.json); and MinDist on the
#   grid frontier of the thesis's simulator (frontier_cell 0.2, batch_grid_mindist_discrete.json,
#   1000 runs per map, the same starts as the exact MinDist's).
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
# MinDist on the grid frontier (README "MinDist on a grid"): 5 shards like the others.
grid_parts=()
for k in $shards; do
  "$cli" batch "$out/batch_grid_mindist_discrete.json" --out "$work/grid_mindist.$k.jsonl" \
      --shard "$k/5" --jobs "$jobs" --resume
  grid_parts+=("$work/grid_mindist.$k.jsonl")
done
"$cli" batch merge "${grid_parts[@]}" --out "$work/grid_mindist.jsonl"
"$cli" stats "$work/grid_mindist.jsonl" --json > "$out/stats_grid_mindist.json.tmp"
mv "$out/stats_grid_mindist.json.tmp" "$out/stats_grid_mindist.json"
"$cli" stats "$work/grid_mindist.jsonl" --svg-dir "$out/plots_grid_mindist" > "$out/stats_grid_mindist.md"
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
    python3 scripts/chapter5_tables.py "$out/stats.json" --override "$out/stats_grid_mindist.json" \
        --title "discrete time, MinDist on the 0.2 m grid frontier, shards $shards of 5" \
        > "$out/tables_discrete_grid_mindist.md"
  fi
  echo "reproduce_chapter5: $mode: $(wc -l < "$work/$mode.jsonl") runs, $(( $(date +%s) - begin )) s wall"
done
