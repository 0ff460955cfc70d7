#!/usr/bin/env bash
# Speed of `discoverage run` at two versions, measured in one session (docs/performance.md):
# runs the same run alternately with each binary, repetitions times, and prints the median
# user CPU time of each, the ratio new/base, and whether the traces are byte-identical.
#
#   scripts/compare_speed.sh [-n REPS] BASE NEW -- RUN-ARGS...
#
# BASE and NEW are discoverage binaries, or git revisions of this repository, which are
# built first (the `discoverage` target only, Release, in /tmp/dcv-speed-REV; ~10 min each
# on 2 cores; an old revision needs the packages it used, e.g. fea896c libeigen3-dev). User
# time, not wall time: the machine may be shared. Example, the main job's
# first 40 s against an older commit:
#   scripts/compare_speed.sh -n 3 fea896c build/cli/discoverage -- \
#       --config results/main_job/run.json --t-max 40
set -euo pipefail
cd "$(dirname "$0")/.."
reps=3
if [[ "${1:-}" == "-n" ]]; then reps="$2"; shift 2; fi
[[ $# -ge 3 && "$3" == "--" ]] || { echo "usage: $0 [-n REPS] BASE NEW -- RUN-ARGS..." >&2; exit 2; }
base="$1"; new="$2"; shift 3

binary_of() {  # a binary path as is, or a revision built into /tmp/dcv-speed-REV
  if [[ -x "$1" && ! -d "$1" ]]; then echo "$1"; return; fi
  local rev; rev=$(git rev-parse --short "$1") || { echo "not a binary or revision: $1" >&2; exit 2; }
  local dir=/tmp/dcv-speed-$rev
  if [[ ! -x "$dir/build/cli/discoverage" ]]; then
    rm -rf "$dir" && git worktree add -f --detach "$dir" "$rev" >/dev/null 2>&1
    cmake -S "$dir" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$dir/build" --target discoverage -j "$(nproc)" >/dev/null
  fi
  echo "$dir/build/cli/discoverage"
}
base_bin=$(binary_of "$base"); new_bin=$(binary_of "$new")
out=$(mktemp -d)
declare -a tb tn
for ((k = 0; k < reps; ++k)); do
  for which in base new; do
    bin=$base_bin; [[ $which == new ]] && bin=$new_bin
    # time's line comes last on stderr, after anything the run printed there
    /usr/bin/time -f "%U" "$bin" run "$@" --out "$out/$which.json" --svg "$out/$which.svg" \
        >/dev/null 2>"$out/err"
    t=$(tail -1 "$out/err")
    if [[ $which == base ]]; then tb+=("$t"); else tn+=("$t"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
mb=$(median "${tb[@]}"); mn=$(median "${tn[@]}")
echo "base $base: user ${tb[*]} s, median $mb s"
echo "new  $new: user ${tn[*]} s, median $mn s"
awk -v a="$mn" -v b="$mb" 'BEGIN {printf "ratio new/base %.3f\n", a / b}'
if cmp -s "$out/base.json" "$out/new.json"; then echo "traces: byte-identical"; else echo "traces: differ"; fi
rm -rf "$out"
