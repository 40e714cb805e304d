#!/usr/bin/env bash
# The sphere order in near-cube cells against the cells of the box's proportions, on
# the paper's wall shear box (docs/runs/wall_shear_near_cubes/NOTES.md): the build
# before (OLD) and the build with near-cube cells (NEW) each prepare the D = 2.5 mm,
# R_n = 1 specimen of the paper-size series on 2 threads and shear it 0.1 mm at
# I = 1e-3; then each shears its own specimen again, three interleaved rounds on 2
# threads and one on 1; the benchmark's cube packings first, whose order the rule
# leaves as it is (the same state hash). Run from the repository root on a quiet
# machine. Usage: window.sh OLD NEW CONFIG OUT
set -uo pipefail
OLD=$1 NEW=$2 CONFIG=$3 OUT=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
slice=(--set shear.inertial_number=1e-3 --set shear.displacement=0.1e-3 --set shear.ramp_displacement=0
       --set shear.residual_from=0 --set output.snapshot_peak=false --set output.snapshot_end=false
       --set output.vtk_interval=0.0 --quiet)
fields() { grep -o '"[a-z_]*wall_s": [0-9.]*\|"shear_steps": [0-9]*\|"e0": [0-9.]*\|"phi_w_max_deg": [0-9.]*' "$1/summary.json" | tr '\n' ' '; }
{
for p in bench/packing_5000.txt runs/bench/packing_30000_seed1_v3.txt; do
  for b in OLD NEW; do echo "bench $b $p $(${!b} bench --packing $p --threads 1 --steps 1000 | grep -o 'hash=[0-9a-f]*\|particle_steps_per_s=[0-9.e+]*' | tr '\n' ' ')"; done
done
for b in OLD NEW; do
  rm -rf "$OUT/prepared_$b"
  ${!b} run "$CONFIG" --threads 2 "${slice[@]}" --set specimen.load='""' --output "$OUT/prepared_$b" > /dev/null 2>&1
  echo "prepared $b $(fields "$OUT/prepared_$b")"
done
for k in 1 2 3; do
  for b in OLD NEW; do
    rm -rf "$OUT/slice_$b$k"
    ${!b} run "$CONFIG" --threads 2 "${slice[@]}" --set specimen.load="\"$OUT/prepared_$b/specimen.state\"" \
      --output "$OUT/slice_$b$k" > /dev/null 2>&1
    echo "slice2 $b $k $(fields "$OUT/slice_$b$k")"
  done
done
for b in OLD NEW; do
  rm -rf "$OUT/slice1_$b"
  ${!b} run "$CONFIG" --threads 1 "${slice[@]}" --set specimen.load="\"$OUT/prepared_$b/specimen.state\"" \
    --output "$OUT/slice1_$b" > /dev/null 2>&1
  echo "slice1 $b $(fields "$OUT/slice1_$b")"
done
cmp "$OUT/prepared_NEW/series.csv" "$OUT/slice_NEW1/series.csv" > /dev/null && echo "NEW: the slice of its saved specimen repeats the prepared run's series"
} 2>&1 | tee "$here/log.txt"
