#!/usr/bin/env bash
# Rate convergence at R_n = 0.1 from one specimen (docs/studies/rate.md): the paper's box
# at D = 2.5 mm, R_n = 0.1, the specimen of docs/runs/paper_D2.5_Rn0.1_ramp (39,285
# grains, e0 = 0.5351, prepared into runs/ramp/specimen_Rn0.1 by that record's run.sh),
# sheared to 7 mm at I = 1e-3, 2.5e-4 and 1e-4 with the 2-d50 ramp, every other key as
# that run had it; one thread each, resumable; then the table and the figure here.
# Usage: docs/runs/rate_D2.5_Rn0.1/run.sh [SANDWALL]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cd "$root"
SANDWALL=${1:-build/release/sandwall} tools/runs/rate_series.sh runs/ramp/specimen_Rn0.1 runs/rate/D2.5_Rn0.1 \
  1e-3 2.5e-4 1e-4 -- --set shear.displacement=7e-3 --set shear.residual_from=3e-3 --set shear.ramp_displacement=1e-3
runs=()
for i in 1e-3 2.5e-4 1e-4; do [ -f "runs/rate/D2.5_Rn0.1/I$i/summary.json" ] && runs+=("runs/rate/D2.5_Rn0.1/I$i"); done
/usr/bin/python3 docs/runs/rate_D2.5_Rn1/compare.py "$here" "${runs[@]}"
