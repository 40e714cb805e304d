#!/usr/bin/env bash
# The lab tests across MPI ranks against one process (docs/engine.md "Domain
# decomposition"). The wall shear test, from one prepared specimen (16 × 10 × 5 d50, as
# tests/cli/resume_test.cpp), 0.4 mm of shear:
#   - by one process, and by 2 and 3 ranks: the same series.csv, snapshots, ParaView
#     files and summary (but its wall times), byte for byte;
#   - a run on 3 ranks killed after its first checkpoint and resumed on 2 ranks, and
#     one on 2 ranks killed and resumed by one process: the same again;
# the quick triaxial test by one process and by 3 ranks; the 2D mode on 2 ranks; the
# wall shear test prepared on 2 ranks, killed in its growth on 3 ranks and resumed on
# 2, killed in its settling at μ_c on 2 and resumed by one process; the μ_c search on 2
# ranks, killed in a trial on 2 and resumed on 3; with
# clumps (the built-in two-sphere shape) the wall shear test (0.3 mm) by one process
# and by 3 ranks, and killed on 2 ranks and resumed by one process, and the quick
# triaxial test, prepared on every rank, by one process and by 2 ranks.
# Usage: lab_tests_on_ranks.sh SANDWALL MPIEXEC SOURCE_DIR WORK_DIR
set -euo pipefail
sandwall=$1 mpiexec=$2 source=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
# The ramp of older versions (0.1·d50): these shear a fraction of a mm.
box=(--set box.length_d50=16 --set box.height_d50=10 --set box.width_d50=5 --set shear.inertial_number=2e-3
  --set shear.ramp_displacement=5e-5)
"$sandwall" run "$source/examples/quick/wall_shear_Rn1.toml" "${box[@]}" --set shear.displacement=0.05e-3 \
  --set shear.residual_from=0 --output "$work/specimen" --quiet --threads 1 > /dev/null
shear=("$source/examples/quick/wall_shear_Rn1.toml" "${box[@]}" --set shear.displacement=0.4e-3
  --set shear.residual_from=0.2e-3 --set "specimen.load=\"$work/specimen/specimen.state\""
  --set checkpoint.every_steps=2000 --quiet --threads 1)

# The run directory's files, but the wall times of the summary and the log's lines
# that carry them.
fingerprint() {
  local dir=$1
  (cd "$dir" && find series.csv $(ls -d specimen.state snapshots vtk 2> /dev/null) -type f | sort | xargs sha256sum)
  python3 - "$dir/summary.json" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if not (k.endswith("_s") or k.endswith("_per_s") or k == "process")}
    return value
print(json.dumps(strip(summary), sort_keys=True))
PY
}

"$sandwall" run "${shear[@]}" --output "$work/alone" > /dev/null
reference=$(fingerprint "$work/alone")
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print('one process:', s['spheres'], 'spheres,', s['leaked'], 'left the box while shearing')" "$work/alone/summary.json"

status=0
compare() {
  local what=$1 dir=$2
  if [ "$(fingerprint "$dir")" == "$reference" ]; then
    echo "same as one process: $what"
  else
    echo "DIFFERENT from one process: $what"
    diff <(echo "$reference") <(fingerprint "$dir") | head -20
    status=1
  fi
}

for ranks in 2 3; do
  "$mpiexec" -np "$ranks" "$sandwall" run "${shear[@]}" --output "$work/ranks$ranks" > /dev/null
  compare "$ranks ranks" "$work/ranks$ranks"
done

# Killed (every rank, as a crash would) once a checkpoint whose driver.json holds
# PATTERN is written, and WAIT seconds more.
killed_after_checkpoint() {
  local dir=$1 pattern=$2 wait=$3 seen=0
  shift 3
  "$@" > /dev/null 2>&1 &
  local launcher=$!
  for _ in $(seq 1 2400); do
    if [ -f "$dir/checkpoint/driver.json" ] && grep -q "$pattern" "$dir/checkpoint/driver.json"; then
      seen=1
      break
    fi
    sleep 0.05
  done
  sleep "$wait"
  pkill -KILL -f -- "--output $dir" || true
  wait "$launcher" && { echo "the run in $dir finished before it was killed"; status=1; }
  [ "$seen" == 1 ] || { echo "no checkpoint with $pattern in $dir"; status=1; }
}
shear_checkpoint='"stage": "shear"'

killed_after_checkpoint "$work/from3to2" "$shear_checkpoint" 0.3 "$mpiexec" -np 3 "$sandwall" run "${shear[@]}" --output "$work/from3to2"
"$mpiexec" -np 2 "$sandwall" resume "$work/from3to2" --quiet --threads 1 > /dev/null
compare "killed on 3 ranks, resumed on 2" "$work/from3to2"

killed_after_checkpoint "$work/from2to1" "$shear_checkpoint" 0.3 "$mpiexec" -np 2 "$sandwall" run "${shear[@]}" --output "$work/from2to1"
"$sandwall" resume "$work/from2to1" --quiet --threads 1 > /dev/null
compare "killed on 2 ranks, resumed by one process" "$work/from2to1"

# The triaxial test (400 grains, to ε1 = 0.10) by one process and by 3 ranks.
triaxial=("$source/examples/triaxial/quick.toml" --set grains.count=400 --quiet --threads 1)
"$sandwall" run "${triaxial[@]}" --output "$work/triaxial_alone" > /dev/null
reference=$(fingerprint "$work/triaxial_alone")
"$mpiexec" -np 3 "$sandwall" run "${triaxial[@]}" --output "$work/triaxial_ranks3" > /dev/null
compare "triaxial test on 3 ranks" "$work/triaxial_ranks3"

# The 2D mode (one layer in plane motion, 40 × 16 d50, 0.3 mm) by one process and 2 ranks.
planar=("$source/examples/paper/wall_shear_2d.toml" --set box.length_d50=40 --set box.height_d50=16
  --set shear.displacement=0.3e-3 --set shear.residual_from=0.1e-3 --quiet --threads 1)
"$sandwall" run "${planar[@]}" --output "$work/planar_alone" > /dev/null
reference=$(fingerprint "$work/planar_alone")
"$mpiexec" -np 2 "$sandwall" run "${planar[@]}" --output "$work/planar_ranks2" > /dev/null
compare "2D mode on 2 ranks" "$work/planar_ranks2"
# The preparation on ranks (growth, settling at μ_c, at σn; every rank steps its
# slab), against one process — their specimen.state too. Checkpoints every 0.12 s, to
# stop inside the preparation.
fresh=("$source/examples/quick/wall_shear_Rn1.toml" "${box[@]}" --set shear.displacement=0.1e-3
  --set shear.residual_from=0.05e-3 --set checkpoint.every_minutes=0.002 --quiet --threads 1)
"$sandwall" run "${fresh[@]}" --output "$work/fresh_alone" > /dev/null
reference=$(fingerprint "$work/fresh_alone")
"$mpiexec" -np 2 "$sandwall" run "${fresh[@]}" --output "$work/fresh_ranks2" > /dev/null
compare "prepared on 2 ranks" "$work/fresh_ranks2"
# A checkpoint of the preparation's phase: growth, compaction (the settling at μ_c, a
# trial of the μ_c search) or normal (the settling after the search).
phase() { echo "\"phase\": \"$1\""; }
killed_after_checkpoint "$work/fresh_from3to2" "$(phase growth)" 0.5 "$mpiexec" -np 3 "$sandwall" run "${fresh[@]}" --output "$work/fresh_from3to2"
"$mpiexec" -np 2 "$sandwall" resume "$work/fresh_from3to2" --quiet --threads 1 > /dev/null
compare "killed in the growth on 3 ranks, resumed on 2" "$work/fresh_from3to2"
killed_after_checkpoint "$work/fresh_settling_from2to1" "$(phase compaction)" 0.2 "$mpiexec" -np 2 "$sandwall" run "${fresh[@]}" --output "$work/fresh_settling_from2to1"
"$sandwall" resume "$work/fresh_settling_from2to1" --quiet --threads 1 > /dev/null
compare "killed in the settling at μ_c on 2 ranks, resumed by one process" "$work/fresh_settling_from2to1"

# The μ_c search on ranks (the quick triaxial cube to e0 = 0.72, five trials), and one
# killed in a trial on 2 ranks and resumed on 3.
sed '/compaction_friction_deg/d' "$source/examples/triaxial/quick.toml" > "$work/search.toml"
search=("$work/search.toml" --set grains.count=400 --set specimen.target_void_ratio=0.72
  --set triaxial.final_axial_strain=0.02 --set checkpoint.every_minutes=0.002 --quiet --threads 1)
"$sandwall" run "${search[@]}" --output "$work/search_alone" > /dev/null
reference=$(fingerprint "$work/search_alone")
"$mpiexec" -np 2 "$sandwall" run "${search[@]}" --output "$work/search_ranks2" > /dev/null
compare "the μ_c search on 2 ranks" "$work/search_ranks2"
killed_after_checkpoint "$work/search_from2to3" "$(phase compaction)" 0.2 "$mpiexec" -np 2 "$sandwall" run "${search[@]}" --output "$work/search_from2to3"
"$mpiexec" -np 3 "$sandwall" resume "$work/search_from2to3" --quiet --threads 1 > /dev/null
compare "killed in the μ_c search on 2 ranks, resumed on 3" "$work/search_from2to3"

# Clumps: a body is owned whole by one rank, its members ghosts on the others.
clumps=(--set 'grains.shape="clump2"' --set material.rolling=false --set wall.rolling=false
  --set box.wall_rolling=false)
"$sandwall" run "$source/examples/quick/wall_shear_Rn1.toml" "${box[@]}" "${clumps[@]}" --set shear.displacement=0.05e-3 \
  --set shear.residual_from=0 --output "$work/clump_specimen" --quiet --threads 1 > /dev/null
shear=("$source/examples/quick/wall_shear_Rn1.toml" "${box[@]}" "${clumps[@]}" --set shear.displacement=0.3e-3
  --set shear.residual_from=0.1e-3 --set "specimen.load=\"$work/clump_specimen/specimen.state\""
  --set checkpoint.every_steps=2000 --quiet --threads 1)
"$sandwall" run "${shear[@]}" --output "$work/clumps_alone" > /dev/null
reference=$(fingerprint "$work/clumps_alone")
"$mpiexec" -np 3 "$sandwall" run "${shear[@]}" --output "$work/clumps_ranks3" > /dev/null
compare "clumps on 3 ranks" "$work/clumps_ranks3"
killed_after_checkpoint "$work/clumps_from2to1" "$shear_checkpoint" 0.3 "$mpiexec" -np 2 "$sandwall" run "${shear[@]}" --output "$work/clumps_from2to1"
"$sandwall" resume "$work/clumps_from2to1" --quiet --threads 1 > /dev/null
compare "clumps killed on 2 ranks, resumed by one process" "$work/clumps_from2to1"
triaxial=("$source/examples/triaxial/quick.toml" --set grains.count=100 --set 'grains.shape="clump2"' --quiet
  --threads 1)
"$sandwall" run "${triaxial[@]}" --output "$work/clump_triaxial_alone" > /dev/null
reference=$(fingerprint "$work/clump_triaxial_alone")
"$mpiexec" -np 2 "$sandwall" run "${triaxial[@]}" --output "$work/clump_triaxial_ranks2" > /dev/null
compare "triaxial test of clumps on 2 ranks" "$work/clump_triaxial_ranks2"
exit $status
