#!/usr/bin/env bash
# Clumps across MPI ranks beside threads (docs/performance.md "Clumps"): the tiled
# packings of docs/runs/bench_clumps_large (96,000 spheres; 48,000 two-sphere clumps of
# 96,000 members), each on 1 thread, 2 threads and 2 ranks of 1 thread, two interleaved
# rounds. Run from the repository root on a quiet machine.
# Usage: window.sh SANDWALL SPHERES_X24 CLUMPS_X12 (tile.py of bench_clumps_large writes them)
set -uo pipefail
sw=$1
here=$(cd "$(dirname "$0")" && pwd)
rate() { grep -o 'hash=[0-9a-f]*\|particle_steps_per_s=[0-9.e+]*' | tr '\n' ' '; }
for file in "$2" "$3"; do
  for round in 1 2; do
    echo "$(basename "$file") round=$round" \
      "1thr $("$sw" bench --packing "$file" --threads 1 --steps 300 | tail -n 1 | rate)" \
      "2thr $("$sw" bench --packing "$file" --threads 2 --steps 300 | tail -n 1 | rate)" \
      "2ranks $(mpiexec -np 2 "$sw" bench --packing "$file" --threads 1 --steps 300 2>&1 | tail -n 1 | rate)"
  done
done 2>&1 | tee "$here/log.txt"
