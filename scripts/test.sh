#!/usr/bin/env bash
# Set-up (packages, configure, build) and every test. The README's test command.
#   scripts/test.sh              # Release build in build/, every test
#   scripts/test.sh --sanitize   # then the ASan + UBSan build in build-sanitize/ and its tests
#                                # (scripts/sanitize.sh; the CI subset when CI=true)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=0
case "${1:-}" in
  "") ;;
  --sanitize) sanitize=1; shift ;;
  *) echo "test.sh: unknown argument '$1' (scripts/test.sh [--sanitize [sanitize.sh arguments]])" >&2
     exit 2 ;;
esac
scripts/setup.sh
if ((sanitize)); then
  exec scripts/sanitize.sh "$@"
fi
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
