#!/bin/bash
# Interleaved rounds on a quiet machine (docs/performance.md, Session 2026-12-17 (night)): sandwall (1 thread, 2 threads, 2 ranks x 1 thread) and the peers (1 and 2 ranks).
cd "$(dirname "$0")/../../.."
export OMP_WAIT_POLICY=passive
B=build/release/sandwall
P4=runs/bench/packing_10000_seed1_v3.txt
P5=runs/bench/packing_100000_seed1_v3.txt
mpi="mpirun --allow-run-as-root -np 2"
# The packings (cached in runs/bench/ after the first time).
for n in 10000 100000; do $B bench --generate $n --steps 1 > /dev/null; done
for round in 1 2 3; do
  for spec in "$P4 2000" "$P5 300"; do
    set -- $spec
    echo "round $round N-file $1 steps $2"
    $B bench --packing $1 --threads 1 --steps $2 | sed 's/^/sw1 /'
    $B bench --packing $1 --threads 2 --steps $2 | sed 's/^/sw2 /'
    $mpi $B bench --packing $1 --threads 1 --steps $2 | sed 's/^/swr2 /'
    PEERS="liggghts lammps" bash bench/peers/run.sh $1 $2 1 | sed 's/^/peer1 /'
    PEERS="liggghts lammps" bash bench/peers/run.sh $1 $2 2 | sed 's/^/peer2 /'
  done
done
