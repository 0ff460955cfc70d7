#!/usr/bin/env bash
# The tests under AddressSanitizer + UndefinedBehaviorSanitizer (docs/testing.md).
# Configures and builds build-sanitize/ (DCV_SANITIZE=ON, RelWithDebInfo at -O1 -g1,
# benchmarks off; build/ is not touched), then runs the sanitized tests so that any
# sanitizer report fails the run. Needs the packages of scripts/setup.sh.
#   scripts/sanitize.sh             # the CI subset when CI=true, every test otherwise
#   scripts/sanitize.sh --subset    # the CI subset (README.md, docs/testing.md)
#   scripts/sanitize.sh --all       # every test
#   scripts/sanitize.sh --all -- -R Geodesic   # arguments after -- go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=build-sanitize

# The CI subset: every test except the long closed-loop runs, which take 10 s to 2.5 min
# each under the sanitizers (about two thirds of the full suite's test time). What stays:
# maps parsing and grid import, all of the engine (explored set, visibility, geodesic
# distance, Voronoi, quadrature, strategies), analysis, the CLI with its short `run`s, the
# mutation test, and the short closed-loop runs (integrators.Exploration.*, the discrete
# four-room runs per strategy, the convex former solver failures, robot dynamics).
# The same list is in docs/testing.md; a new test is in the subset unless named here.
subset_exclude='^integrators\.(RealMaps\.'
subset_exclude+='|Scenario\.(PassageTwoRobotsStallsAboveNRobotBoundAndCompletesBelow|ContinuousRunIsDeterministic)'
subset_exclude+='|Strategies/TurtleBotDiscrete\.'
subset_exclude+='|Strategies/FourRoomsContinuousEachStrategy\.ThreeRobotsShortHorizon/(centroidal|orientation)'
subset_exclude+='|Library/FormerSolverFailures\.Explore/four_rooms_'
subset_exclude+='|Runs/ClosedLoopStress\.(GeneratedObstacleFields/.*|[A-Za-z]+/continuous.*|LibraryMaps/discrete_eps))'
# The schema check runs ten `discoverage run`s; its subject is the files, not the sanitizers.
subset_exclude+='|^cli\.JsonSchemas\.'
# The analysis module's simulations (seeded runs of verify and compare, 1.3-2.3 s each in
# Release); the library's own code stays in the subset through the other analysis tests.
subset_exclude+='|^analysis\.(TheoremVerification\.(Passage|NarrowPassage)PredictionAgreesWithSimulation|TimeModeComparison\.(CoverageDiscreteDescendsHForSmallTauAndReachesTheSameCVT|ExplorationMilestonesAreSecondsAndReproducible))'
subset_exclude+='|^cli\.(CliCompare\.TextTableAndPlotAreReproducible|CliVerify\.(RunKIsTheRunWithSeedSPlusK|SameCommandGivesByteIdenticalOutput))'
# OpenMPI's own allocations are not freed at MPI_Finalize: LeakSanitizer would report them.
subset_exclude+='|^cli\.CliBatch\.MpiRanksTakeRunsDynamically'

mode=${CI:+subset}
mode=${mode:-all}
ctest_args=()
while (($#)); do
  case "$1" in
    --subset) mode=subset ;;
    --all) mode=all ;;
    --) shift; ctest_args=("$@"); break ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "sanitize.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

jobs=$(nproc 2>/dev/null || echo 2)

# The first report ends the process (halt_on_error, -fno-sanitize-recover) with exit code 86,
# which no test expects: a report in a `discoverage` process that a CLI test starts fails the
# test too. ASan/LSan reports also go to files in $logs (<name>.<exe>.<pid>), printed below;
# UBSan reports go to stderr (GCC 12 ignores its log_path next to ASan).
logs=$root/$build/sanitizer-logs
supp=$root/cmake/sanitizers
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:exitcode=86:check_initialization_order=1:strict_init_order=1:log_exe_name=1:log_path=$logs/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:suppressions=$supp/ubsan.supp:log_path=$logs/ubsan"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp"

report_logs() {
  local found=0 f
  for f in "$logs"/*; do
    [ -e "$f" ] || continue
    found=1
    echo "==== sanitizer report $f"
    cat "$f"
  done
  return $((!found))
}

rm -rf "$logs"
mkdir -p "$logs"
# -O1: the usual sanitizer level. -g1 (line tables): the same symbolised stack traces, inlined
# frames included, as -g at 60 % of its compile time. Ninja if there is one (a new folder only:
# an existing one keeps its generator).
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DDCV_SANITIZE=ON -DDCV_BUILD_TESTS=ON -DDCV_BUILD_BENCH=OFF \
  -DDCV_WARNINGS_AS_ERRORS=OFF >/dev/null
# Test discovery runs the test executables, so a report can already stop the build.
t0=$SECONDS
if ! cmake --build "$build" -j "$jobs"; then
  report_logs || true
  exit 1
fi
echo "sanitize: build took $((SECONDS - t0)) s"

filter=()
if [ "$mode" = subset ]; then filter=(-E "$subset_exclude"); fi
echo "sanitize: running the $mode suite in $build"
t0=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1200 \
  --test-output-size-passed 1000000 "${filter[@]}" "${ctest_args[@]}" || status=1
echo "sanitize: tests took $((SECONDS - t0)) s"
if report_logs; then
  echo "sanitize: sanitizer reports above (logs in $logs)" >&2
  status=1
fi
# UBSan prints to stderr whatever log_path says (GCC 12, ASan + UBSan): look for reports in
# the output ctest kept, passed tests included.
last=$build/Testing/Temporary/LastTest.log
pattern='runtime error:|ERROR: (AddressSanitizer|LeakSanitizer)|SUMMARY: (Address|UndefinedBehavior)Sanitizer'
if [ -f "$last" ] && grep -qE "$pattern" "$last"; then
  echo "sanitize: sanitizer reports in the test output ($last):" >&2
  grep -nE "$pattern" "$last" >&2
  status=1
fi
if ((status)); then echo "sanitize: FAILED" >&2; else echo "sanitize: clean"; fi
exit $status
