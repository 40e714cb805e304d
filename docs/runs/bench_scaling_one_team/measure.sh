#!/bin/bash
# The measurements of docs/performance.md "one team per step", in order, on a quiet
# machine, from the repository root; PREVIOUS_BINARY is the build of the stop before.
set -u
PEERS=${PEERS:?the directory of the reference codes (YADE, LIGGGHTS, LAMMPS) and their run.sh}
NEW=build/release/sandwall
OLD=PREVIOUS_BINARY
P=bench/packing_5000.txt
b() { "$@" 2>&1 | tail -1; }
echo "== 5000 around peers $(date)"
for r in 1 2 3; do for t in 1 2; do b $NEW bench --packing $P --threads $t; done; done
bash "$PEERS/run.sh" $P 2000 1
bash "$PEERS/run.sh" $P 2000 2
for r in 4 5 6; do for t in 1 2; do b $NEW bench --packing $P --threads $t; done; done
echo "== 5000 interleaved previous stop / this one $(date)"
for r in 1 2 3 4 5; do for t in 1 2; do echo "old $(b $OLD bench --packing $P --threads $t)"; echo "new $(b $NEW bench --packing $P --threads $t)"; done; done
echo "== scaling $(date)"
/usr/bin/python3 tools/bench/scaling.py $NEW runs/this_stop/scaling --cache runs/bench
echo "== 1e6 with rebuilds $(date)"
for t in 1 2; do b $NEW bench --packing runs/bench/packing_1000000_seed1_v2.txt --steps 1500 --warmup 0 --threads $t; done
echo "== wall shear slice $(date)"
for t in 1 2; do rm -rf runs/this_stop/slice_t$t; $NEW run examples/quick/wall_shear_Rn1.toml --set specimen.load=runs/quick_rn_snap/roughness=1.0/specimen.state --set shear.displacement=0.5e-3 --set shear.residual_from=0.25e-3 --threads $t --output runs/this_stop/slice_t$t --quiet | tail -1; grep -E "particle_steps|state_hash|shear_seconds|wall" runs/this_stop/slice_t$t/summary.json | head -8; done
echo "== 1e5 peers $(date)"
P5=runs/bench/packing_100000_seed1_v2.txt
for r in 1 2 3; do b $NEW bench --packing $P5 --steps 200 --threads 1; done
bash "$PEERS/run.sh" $P5 200 1

echo "== profile $(date)"
for t in 1 2; do perf record -e cpu-clock -F 4000 -o runs/this_stop/perf_t$t.data $NEW bench --packing $P --threads $t --steps 6000 2>&1 | tail -1; perf report -i runs/this_stop/perf_t$t.data --no-children --sort pid,dso,sym --stdio 2>&1 | grep "%" | head -14; done
echo "== profile done $(date)"
