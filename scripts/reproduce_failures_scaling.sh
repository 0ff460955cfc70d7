#!/usr/bin/env bash
# Beyond chapter 5, with the same machinery (results/failures/README.md,
# results/scaling/README.md):
#   robot failures: four rooms, N = 4, discrete time, the thesis's parameters otherwise;
#     k = 0…3 robots fail at iteration 40, against k robots failing at 0 (= N − k robots from
#     the start); 40 runs per cell and strategy (results/failures/batch_failures.json);
#   scaling: N = 1…12 on four rooms and the generated obstacle field, time to 90 % and wall
#     time per run, 10 runs per cell and strategy (results/scaling/batch_scaling.json).
# Each batch resumes (--resume) from build/beyond/: a killed reproduction continues.
#   scripts/reproduce_failures_scaling.sh [--jobs J] [--only failures|scaling]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/cli/discoverage
jobs=$(nproc 2>/dev/null || echo 2)
studies="failures scaling"
while (($#)); do
  case "$1" in
    --jobs) jobs=$2; shift ;;
    --only) studies=$2; shift ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce_failures_scaling.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$cli" ] || { echo "reproduce_failures_scaling.sh: build first (scripts/setup.sh)" >&2; exit 2; }
work=build/beyond
mkdir -p "$work"
for study in $studies; do
  case "$study" in
    failures) rows=failures; cols=strategy; wall="" ;;
    scaling) rows=robots; cols=strategy; wall=--wall ;;
    *) echo "reproduce_failures_scaling.sh: unknown study '$study'" >&2; exit 2 ;;
  esac
  out=results/$study
  begin=$(date +%s)
  "$cli" batch "$out/batch_$study.json" --out "$work/$study.jsonl" --jobs "$jobs" --resume
  "$cli" stats "$work/$study.jsonl" --json > "$out/stats.json.tmp"
  mv "$out/stats.json.tmp" "$out/stats.json"
  "$cli" stats "$work/$study.jsonl" --svg-dir "$out/plots" > "$out/stats.md"
  python3 scripts/pivot_table.py "$out/stats.json" --rows "$rows" --cols "$cols" $wall \
      --fractions 0.9,1.0 --title "$study" > "$out/tables.md"
  echo "reproduce_failures_scaling: $study: $(wc -l < "$work/$study.jsonl") runs, $(( $(date +%s) - begin )) s wall"
done
