#!/usr/bin/env bash
# Builds the unit and physics tests with AddressSanitizer and UndefinedBehaviorSanitizer
# and runs them; any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh sanitize
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --preset sanitize -L 'unit|physics' "$@"
