#!/usr/bin/env bash
# Times the reference DEM codes on one dense packing, the same work the engine's own
# throughput benchmark does: spheres with rolling resistance, friction 18 deg,
# six plane walls, dt 2.3e-7 s, 200 warm-up steps then STEPS timed steps.
# Prints one line per code: particle-steps per second of the timed loop.
# Usage: bench/peers/run.sh [PACKING] [STEPS] [RANKS]
#   PACKING: "# box Lx Ly Lz" then "x y z r" per line (SI; `sandwall export` and
#            `sandwall bench --generate N` write it); default bench/packing_5000.txt
# PEERS="liggghts lammps" times only those (default: all three; YADE is the slowest by
# far at 10^5 spheres and more).
# Installs yade, liggghts and lammps from Debian on first use.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
packing=$(realpath "${1:-$here/../packing_5000.txt}")
steps=${2:-2000}
ranks=${3:-1}
peers=" ${PEERS:-yade liggghts lammps} "
need=()
command -v yade >/dev/null || need+=(yade)
command -v liggghts >/dev/null || need+=(liggghts)
command -v lmp >/dev/null || need+=(lammps)
if ((${#need[@]})); then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
n=$(grep -vc '^#' "$packing")
read -r lx ly lz < <(head -1 "$packing" | awk '{print $3, $4, $5}')
/usr/bin/python3 "$here/to_lammps_data.py" "$packing" "$work/p.data" >/dev/null
mpi=(); ((ranks > 1)) && mpi=(mpirun --allow-run-as-root -np "$ranks")
pss() { awk -v n="$n" -v s="$steps" '/Loop time/ {t=$4} END {printf "%.3e", n*s/t}'; }
echo "peers: N=$n steps=$steps ranks/threads=$ranks"
if [[ $peers == *" yade "* ]]; then
  (cd "$work" && yade -n -x -j"$ranks" "$here/yade_bench.py" "$packing" "$steps" 2>&1 | grep RESULT | sed 's/.*particle_steps_per_s=\([^ ]*\).*/yade     particle_steps_per_s=\1/')
fi
if [[ $peers == *" liggghts "* ]]; then
  echo "liggghts particle_steps_per_s=$(cd "$work" && "${mpi[@]}" liggghts -in "$here/liggghts_bench.in" -var data p.data -var lx "$lx" -var ly "$ly" -var lz "$lz" -var steps "$steps" -log none 2>&1 | pss)"
fi
if [[ $peers == *" lammps "* ]]; then
  echo "lammps   particle_steps_per_s=$(cd "$work" && "${mpi[@]}" lmp -in "$here/lammps_bench.in" -var data p.data -var lx "$lx" -var ly "$ly" -var lz "$lz" -var steps "$steps" -log none 2>&1 | pss)"
fi
