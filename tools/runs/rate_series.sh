#!/usr/bin/env bash
# Rate convergence from one specimen (docs/studies/rate.md): the wall shear run RUN (its
# effective configuration and saved specimen.state) sheared again at each inertial
# number I, every other key as RUN had it — the same specimen, the same start of shear —
# into OUT/I<I>/. One thread each, in turn; a run stopped midway resumes where it stopped.
#
# Keys after `--` (`--set key=value ...`) are set over RUN's for every fresh run — e.g.
# the shear length and the start of shear where RUN only prepared the specimen.
#
#   rate_series.sh RUN OUT I [I ...] [-- --set key=value ...]
#   (SANDWALL: the executable, default build/release/sandwall)
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 RUN OUT I [I ...] [-- --set key=value ...]" >&2; exit 2; }
run=$(cd "$1" && pwd) out=$2
shift 2
rates=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  rates+=("$1")
  shift
done
[ $# -gt 0 ] && shift
extra=("$@")
sandwall=${SANDWALL:-build/release/sandwall}
[ -f "$run/specimen.state" ] || { echo "$0: $run has no specimen.state" >&2; exit 2; }
mkdir -p "$out"
for rate in "${rates[@]}"; do
  dir="$out/I$rate"
  if [ -f "$dir/summary.json" ]; then continue; fi
  if [ -f "$dir/config.effective.toml" ]; then
    "$sandwall" resume "$dir" --quiet
  else
    "$sandwall" run "$run/config.effective.toml" --quiet --set shear.inertial_number="$rate" \
      --set specimen.load="\"$run/specimen.state\"" --set run.threads=1 "${extra[@]}" --output "$dir"
  fi
done
