#!/bin/bash
# The measurements of docs/performance.md "per-phase balance", in order, on a quiet
# machine, from the repository root. NEW is this stop's build, PREV the stop before's,
# OUT a directory for the scaling CSV, the slices and the profiles.
set -u
PEERS=${PEERS:?the directory of the reference codes (YADE, LIGGGHTS, LAMMPS) and their run.sh}
NEW=${NEW:-build/release/sandwall}
PREV=${PREV:?the build of the stop before}
OUT=${OUT:-runs/this_stop}
RUNS=${RUNS:-runs}  # holds bench/ (the generated packings) and quick_rn_snap/ (the quick specimens)
P=bench/packing_5000.txt
b() { "$@" 2>&1 | tail -1; }
mkdir -p $OUT
echo "== 5000 around peers $(date)"
for r in 1 2 3; do for t in 1 2; do b $NEW bench --packing $P --threads $t; done; done
bash "$PEERS/run.sh" $P 2000 1
bash "$PEERS/run.sh" $P 2000 2
for r in 4 5 6; do for t in 1 2; do b $NEW bench --packing $P --threads $t; done; done
echo "== 5000 interleaved previous stop / this one $(date)"
for r in 1 2 3 4 5; do for t in 1 2; do echo "old $(b $PREV bench --packing $P --threads $t)"; echo "new $(b $NEW bench --packing $P --threads $t)"; done; done
echo "== wall shear slice $(date)"
for r in 1 2; do for t in 1 2; do for v in PREV NEW; do
  d=$OUT/slice_${v}_t${t}_$r; rm -rf $d
  ${!v} run examples/quick/wall_shear_Rn1.toml --set specimen.load=$RUNS/quick_rn_snap/roughness=1.0/specimen.state --set shear.displacement=0.5e-3 --set shear.residual_from=0.25e-3 --threads $t --output $d --quiet > /dev/null
  echo "$v threads=$t $(grep -E '"(particle_steps_per_s|state_hash)"' $d/summary.json | tr -d '\n ')"
done; done; done
echo "== scaling $(date)"
/usr/bin/python3 tools/bench/scaling.py $NEW $OUT/scaling --cache $RUNS/bench
echo "== profile $(date)"
for t in 1 2; do perf record -e cpu-clock -F 4000 -o $OUT/perf_t$t.data $NEW bench --packing $P --threads $t --steps 6000 2>&1 | tail -1; perf report -i $OUT/perf_t$t.data --no-children --sort pid,dso,sym --stdio 2>&1 | grep "%" | head -14; done
echo "== done $(date)"
