#!/usr/bin/env bash
# The paper-size wall shear row with clumps (docs/studies/clumps.md): the paper's box
# (examples/paper/wall_shear_dense.toml: 200 × 40 d50, R_n = 1, σn = 100 kPa, to
# u_x = 7 mm) at D = 2.5 mm (5 d50, shown within the bands of D = 5 mm for spheres,
# docs/validation.md), I = 1e-3 as the paper-size series' fast variant, its grains the
# built-in 2-sphere clump (aspect ratio 1.5) without rolling resistance at the grains
# and the walls. One thread; resumable (run it again after a stop). Writes the run into
# WORK (default runs/wall_shear_paper_clumps), its summary beside this script.
# Usage: docs/runs/wall_shear_paper_clumps/run.sh [SANDWALL] [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
sandwall=${1:-$root/build/release/sandwall}
work=${2:-$root/runs/wall_shear_paper_clumps}
name=clump2_D2.5_Rn1.0
mkdir -p "$work"
if [ ! -f "$work/$name/summary.json" ]; then
  if [ -f "$work/$name/config.effective.toml" ]; then
    OMP_WAIT_POLICY=passive "$sandwall" resume "$work/$name" --quiet
  else
    OMP_WAIT_POLICY=passive "$sandwall" run "$root/examples/paper/wall_shear_dense.toml" --set box.width_d50=5 \
      --set shear.inertial_number=1e-3 --set 'grains.shape="clump2"' --set material.rolling=false \
      --set wall.rolling=false --set box.wall_rolling=false --threads 1 --quiet --output "$work/$name"
  fi
fi
sed "s|$root/||g" "$work/$name/summary.json" > "$here/${name}_summary.json"
