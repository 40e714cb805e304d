#!/bin/bash
# The size curve (tools/bench/scaling.py) and 10^6 spheres beside LIGGGHTS, two rounds
# (docs/performance.md, Session 2026-12-17 (night)).
cd "$(dirname "$0")/../../.."
export OMP_WAIT_POLICY=passive
B=build/release/sandwall
P6=runs/bench/packing_1000000_seed1_v3.txt
$B bench --generate 1000000 --steps 1 > /dev/null
/usr/bin/python3 tools/bench/scaling.py $B docs/runs/bench_scaling_2026-12-17/out --cache runs/bench --repeats 3 > docs/runs/bench_scaling_2026-12-17/out.log 2>&1
for round in 1 2; do
  $B bench --packing $P6 --threads 1 --steps 100 | sed 's/^/sw1 /'
  $B bench --packing $P6 --threads 2 --steps 100 | sed 's/^/sw2 /'
  mpirun --allow-run-as-root -np 2 $B bench --packing $P6 --threads 1 --steps 100 | sed 's/^/swr2 /'
  PEERS="liggghts" bash bench/peers/run.sh $P6 100 1 | sed 's/^/peer1 /'
  PEERS="liggghts" bash bench/peers/run.sh $P6 100 2 | sed 's/^/peer2 /'
done
