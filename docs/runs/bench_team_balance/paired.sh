#!/bin/bash
# Pairs each sandwall benchmark with a LIGGGHTS run of the same packing right after
# it (the same commands as the reference codes' run.sh in $PEERS), for 1 and 2 threads/ranks, ROUNDS
# times: this VM changes speed within minutes (docs/performance.md), so a ratio is
# only as good as the peer measured beside it. From the repository root.
set -u
PEERS=${PEERS:?the directory of the reference codes (YADE, LIGGGHTS, LAMMPS) and their run.sh}
NEW=${NEW:-build/release/sandwall}
PREV=${PREV:?the build of the stop before}
ROUNDS=${ROUNDS:-8}
P=$(realpath bench/packing_5000.txt)
here=$(realpath "$PEERS")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$here/to_lammps_data.py" "$P" "$work/p.data" > /dev/null
read -r lx ly lz < <(head -1 "$P" | awk '{print $3, $4, $5}')
rate() { sed 's/.*particle_steps_per_s=//'; }
liggghts_rate() {
  local mpi=(); (($1 > 1)) && mpi=(mpirun --allow-run-as-root -np "$1")
  (cd "$work" && "${mpi[@]}" liggghts -in "$here/liggghts_bench.in" -var data p.data -var lx "$lx" -var ly "$ly" \
    -var lz "$lz" -var steps 2000 -log none 2>&1 | awk '/Loop time/ {t=$4} END {printf "%.4e", 5000*2000/t}')
}
for r in $(seq $ROUNDS); do
  for t in 2 1; do
    new=$($NEW bench --packing $P --threads $t 2>&1 | tail -1 | rate)
    lig=$(liggghts_rate $t)
    prev=$($PREV bench --packing $P --threads $t 2>&1 | tail -1 | rate)
    echo "round=$r threads=$t new=$new liggghts=$lig prev=$prev"
  done
done
