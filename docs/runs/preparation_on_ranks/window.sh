#!/usr/bin/env bash
# The preparation on MPI ranks beside threads (docs/performance.md "Domain
# decomposition"): the quick wall shear box (examples/quick/wall_shear_Rn1.toml, 3,774
# grains; growth, settling at μ_c and at σn) prepared on 1 thread, 2 threads and 2 ranks
# of 1 thread, 0.01 mm of shear after it; each run's preparation wall time from its
# summary and its specimen.state's checksum. Run from the repository root on a quiet
# machine. Usage: window.sh SANDWALL WORK
set -uo pipefail
sw=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
args=(examples/quick/wall_shear_Rn1.toml --set shear.displacement=1e-5 --set shear.residual_from=0 --quiet --overwrite)
{
for how in "1thread" "2threads" "2ranks"; do
  case $how in
    1thread) "$sw" run "${args[@]}" --threads 1 --output "$work/$how" > /dev/null ;;
    2threads) "$sw" run "${args[@]}" --threads 2 --output "$work/$how" > /dev/null ;;
    2ranks) mpiexec -np 2 "$sw" run "${args[@]}" --threads 1 --output "$work/$how" > /dev/null ;;
  esac
  echo "$how preparation_wall_s=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(round(s['preparation_wall_s'], 1), s['preparation_steps'])" "$work/$how/summary.json") specimen $(sha256sum < "$work/$how/specimen.state" | cut -c1-16)"
done
} 2>&1 | tee "$here/log.txt"
