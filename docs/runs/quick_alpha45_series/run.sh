#!/usr/bin/env bash
# The paper's announced next step (its §5.4): grooves of one inclination, α_g = 45°
# (s_g = 2·h_g), at R_n = 0.25, 0.5, 1 and 2, in the quick box; R_n = 1 with three seeds
# — beside the Table 2 series of fixed s_g = 2·d50, run alike. Runs into WORK (default
# runs/quick_alpha45_series), each resumable (`sandwall resume DIR`); copies each
# finished run's summary beside this script.
# Usage: docs/runs/quick_alpha45_series/run.sh [SANDWALL] [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
sandwall=${1:-$root/build/release/sandwall}
work=${2:-$root/runs/quick_alpha45_series}
mkdir -p "$work"
run() {
  local name=$1
  shift
  if [ -f "$work/$name/summary.json" ]; then :
  elif [ -f "$work/$name/config.effective.toml" ]; then "$sandwall" resume "$work/$name" --quiet > /dev/null
  else "$sandwall" run "$root/examples/quick/wall_shear_Rn1.toml" "$@" --output "$work/$name" --threads 1 --quiet > /dev/null
  fi
  cp "$work/$name/summary.json" "$here/${name}_summary.json"
}
for rn in 0.25 0.5 2; do
  run "Rn${rn}" --set wall.roughness=$rn --set wall.spacing_d50=$(python3 -c "print(2 * $rn)")
done
for seed in 1 2 3; do
  run "Rn1_seed${seed}" --set run.seed=$seed
done
# Table 2's series beside it, s_g = 2·d50 (R_n = 1 is the same run in both).
for rn in 0.25 0.5 2; do
  run "Rn${rn}_s2" --set wall.roughness=$rn
done
