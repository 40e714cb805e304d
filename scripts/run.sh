#!/usr/bin/env bash
# Quick start, part 1: set up, build, and run `sandwall` (arguments are passed on;
# with none it runs the quick wall shear test, examples/quick/wall_shear_Rn1.toml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release
exec build/release/sandwall "$@"
