#!/usr/bin/env bash
# Clump-member-steps/s at 8,000 and 96,000 members beside spheres at 4,000 and 96,000
# (docs/performance.md "Clumps"): the packings of docs/runs/bench_clumps_yade (the
# 4,000-grain triaxial specimens, spheres and two-sphere clumps) and copies of them
# tiled by tile.py (clumps 3 × 2 × 2, spheres 4 × 3 × 2, a largest diameter between
# copies); three interleaved rounds on 1 and 2 threads; YADE once on the tiled clumps.
# Run from the repository root on a quiet machine.
# Usage: window.sh SANDWALL SPHERES CLUMPS (the two small packings)
set -uo pipefail
sw=$1 spheres=$2 clumps=$3
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
python3 "$here/tile.py" "$clumps" "$tmp/clumps_x12.txt" 3 2 2
python3 "$here/tile.py" "$spheres" "$tmp/spheres_x24.txt" 4 3 2
{
for threads in 1 2; do
  for round in 1 2 3; do
    for p in "$spheres:2000" "$clumps:2000" "$tmp/spheres_x24.txt:300" "$tmp/clumps_x12.txt:300"; do
      file=${p%:*} steps=${p##*:}
      echo "threads=$threads round=$round $(basename "$file") $("$sw" bench --packing "$file" --threads "$threads" --steps "$steps" | tail -n 1 | grep -o 'N=[0-9]*\|hash=[0-9a-f]*\|particle_steps_per_s=[0-9.e+]*' | tr '\n' ' ')"
    done
  done
done
echo "yade threads=1 clumps_x12.txt $(cd "$tmp" && yade -n -x -j1 "$here/../../../bench/peers/yade_bench.py" "$tmp/clumps_x12.txt" 300 2>&1 | grep RESULT | grep -o 'particle_steps_per_s=[0-9.e+]*')"
} 2>&1 | tee "$here/log.txt"
