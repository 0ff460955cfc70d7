#!/usr/bin/env bash
# Set-up (packages, configure, build) and every test. The README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
