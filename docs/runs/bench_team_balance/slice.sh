#!/bin/bash
# The wall shear slice of docs/performance.md, interleaved: the quick R_n = 1 specimen
# sheared 0.5 mm (40,996 steps), this stop's binary and the previous stop's, on 2 and
# 1 threads. RUNS holds quick_rn_snap/ (the quick specimens); OUT the run directories.
set -u
NEW=${NEW:-build/release/sandwall}
PREV=${PREV:?the build of the stop before}
RUNS=${RUNS:-runs}
OUT=${OUT:-runs/this_stop}
for t in 2 2 2 1 1; do for v in PREV NEW; do
  d=$OUT/slice_$v; rm -rf $d
  ${!v} run examples/quick/wall_shear_Rn1.toml --set specimen.load=$RUNS/quick_rn_snap/roughness=1.0/specimen.state \
    --set shear.displacement=0.5e-3 --set shear.residual_from=0.25e-3 --threads $t --output $d --quiet > /dev/null
  echo "$v threads=$t $(grep -E '"(particle_steps_per_s|state_hash)"' $d/summary.json | tr -d '\n ')"
done; done
