#!/usr/bin/env bash
# Rate convergence at R_n = 1 from one specimen (docs/studies/rate.md "Three rates from
# one specimen"): the paper's box at D = 2.5 mm sheared to 7 mm at I = 1e-4 (it prepares
# the specimen), then that specimen sheared again at 1e-3 and 2.5e-4, every other key as
# the first run had it, one thread each; then the table and the figure beside this file.
# Hours: about 5 h of one core at 1e-4, 1.7 h at 2.5e-4, 0.6 h at 1e-3. Resumable: run it
# again after a stop.
# Usage: docs/runs/rate_D2.5_Rn1/run.sh [SANDWALL]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cd "$root"
sandwall=${1:-build/release/sandwall}
base=runs/paper/D2.5_Rn1_I1e-4
if [ ! -f "$base/summary.json" ]; then
  if [ -f "$base/config.effective.toml" ]; then
    "$sandwall" resume "$base" --quiet
  else
    "$sandwall" run "$here/config_I1e-4.toml" --quiet --output "$base"
  fi
fi
SANDWALL=$sandwall tools/runs/rate_series.sh "$base" runs/rate/D2.5_Rn1 1e-3 2.5e-4
/usr/bin/python3 "$here/compare.py" "$here" runs/rate/D2.5_Rn1/I1e-3 runs/rate/D2.5_Rn1/I2.5e-4 "$base"
