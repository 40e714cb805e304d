#!/usr/bin/env bash
# The oedometer's K0 against Jaky's with the triaxial friction angle of the same grains
# (docs/validation.md "Oedometer"): the quick examples with 500 and 2000 grains, and the
# 500-grain oedometer at two slower rates. Writes the runs into WORK (default
# runs/oedometer_k0) and their summaries beside this script.
# Usage: docs/runs/oedometer_k0/run.sh [SANDWALL] [WORK]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
sandwall=${1:-$root/build/release/sandwall}
work=${2:-$root/runs/oedometer_k0}
mkdir -p "$work"
run() {
  local name=$1
  shift
  "$sandwall" run "$@" --output "$work/$name" --threads 1 --quiet --overwrite > /dev/null
  cp "$work/$name/summary.json" "$here/${name}_summary.json"
}
run triaxial_500 "$root/examples/triaxial/quick.toml"
run triaxial_2000 "$root/examples/triaxial/quick.toml" --set grains.count=2000
run oedometer_500 "$root/examples/oedometer/quick.toml"
run oedometer_500_I2.5e-4 "$root/examples/oedometer/quick.toml" --set oedometer.inertial_number=2.5e-4
run oedometer_500_I1e-4 "$root/examples/oedometer/quick.toml" --set oedometer.inertial_number=1e-4
run oedometer_2000 "$root/examples/oedometer/quick.toml" --set grains.count=2000
/usr/bin/python3 - "$work" <<'PY'
import csv, json, math, os, sys
work = sys.argv[1]
def phi_end(run):
    rows = list(csv.DictReader(open(os.path.join(work, run, "series.csv"))))
    s1, s3 = float(rows[-1]["sigma1_Pa"]), float(rows[-1]["sigma3_Pa"])
    return math.degrees(math.asin((s1 - s3) / (s1 + s3)))
print("| grains, I | K0 | Jaky φ_max / φ at ε1 = 10 % | M loading / unloading MPa | C_c / C_s | e recovered |")
for n in ("500", "2000"):
    tx = json.load(open(os.path.join(work, f"triaxial_{n}", "summary.json")))
    pm, pe = tx["phi_max_deg"], phi_end(f"triaxial_{n}")
    for suffix, rate in (("", "1e-3"), ("_I2.5e-4", "2.5e-4"), ("_I1e-4", "1e-4")):
        name = f"oedometer_{n}{suffix}"
        if not os.path.isdir(os.path.join(work, name)):
            continue
        s = json.load(open(os.path.join(work, name, "summary.json")))
        rows = list(csv.DictReader(open(os.path.join(work, name, "series.csv"))))
        recovered = (float(rows[-1]["void_ratio"]) - s["e_at_max"]) / (s["e0"] - s["e_at_max"])
        print(f"| {n}, {rate} | {s['K0_loading']:.3f} | {1 - math.sin(math.radians(pm)):.3f} ({pm:.1f}°) / "
              f"{1 - math.sin(math.radians(pe)):.3f} ({pe:.1f}°) | {s['constrained_modulus_loading_MPa']:.1f} / "
              f"{s['constrained_modulus_unloading_MPa']:.1f} | {s['compression_index_Cc']:.4f} / "
              f"{s['swelling_index_Cs']:.4f} | {100 * recovered:.0f} % |")
PY
