#!/usr/bin/env bash
# Configures and builds a preset (default: release) with Ninja.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
if [ ! -f "build/$preset/CMakeCache.txt" ]; then
  cmake --preset "$preset" -G Ninja >/dev/null
fi
cmake --build --preset "$preset" -- -j"$(nproc)"
