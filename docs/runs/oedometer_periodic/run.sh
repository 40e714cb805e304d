#!/usr/bin/env bash
# The oedometer with periodic sides against the walled cube (docs/studies/oedometer.md
# "A cell with periodic sides"): the quick example's 500 grains at seeds 1–3 in both
# boxes, and 2000 grains at seed 1 in both. Writes the runs into WORK (default
# runs/oedometer_periodic), their summaries beside this script, and prints the table.
# Usage: docs/runs/oedometer_periodic/run.sh [SANDWALL] [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
sandwall=${1:-$root/build/release/sandwall}
work=${2:-$root/runs/oedometer_periodic}
mkdir -p "$work"
run() {
  local name=$1
  shift
  "$sandwall" run "$root/examples/oedometer/quick.toml" "$@" --output "$work/$name" --threads 1 --quiet \
    --overwrite > /dev/null
  cp "$work/$name/summary.json" "$here/${name}_summary.json"
}
for lateral in walls periodic; do
  for seed in 1 2 3; do run "${lateral}_500_seed$seed" --set "oedometer.lateral=\"$lateral\"" --set run.seed=$seed; done
  run "${lateral}_2000_seed1" --set "oedometer.lateral=\"$lateral\"" --set grains.count=2000
done
/usr/bin/python3 - "$here" <<'PY'
import json, os, sys
here = sys.argv[1]
print("| box | grains, seed | e0 | e at 800 kPa | K0 loading | K0 unloaded (50 kPa) | M loading / unloading, MPa | C_c / C_s |")
print("|---|---|---|---|---|---|---|---|")
for lateral in ("walls", "periodic"):
    for tag in ("500_seed1", "500_seed2", "500_seed3", "2000_seed1"):
        s = json.load(open(os.path.join(here, f"{lateral}_{tag}_summary.json")))
        n, seed = tag.split("_seed")
        print(f"| {lateral} | {n}, {seed} | {s['e0']:.4f} | {s['e_at_max']:.4f} | {s['K0_loading']:.3f} | "
              f"{s['K0_unloaded']:.2f} | {s['constrained_modulus_loading_MPa']:.1f} / "
              f"{s['constrained_modulus_unloading_MPa']:.1f} | {s['compression_index_Cc']:.4f} / "
              f"{s['swelling_index_Cs']:.4f} |")
PY
