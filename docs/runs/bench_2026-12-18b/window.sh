# The mesh contact rule of cbb2060 timed (2026-12-18, queue paused): the paper-size wall shear slice
# (R_n = 0.5, 0.1 mm, 2 threads) with the build before it (OLD, of 63dc1b1) and after (NEW, of e12b824), three
# interleaved rounds, then the benchmark packing on 1 thread with both and LIGGGHTS on 1 rank. Output: log.txt.
cd "$(dirname "$0")/../../.."
OLD=runs/bin/sandwall-63dc1b1; NEW=runs/bin/sandwall-e12b824
out=runs/bench/slice_2026-12-18b
slice() { rm -rf $out/$2; /usr/bin/time -f "$1 %e s" $3 run examples/paper/wall_shear_dense.toml --threads 2 --set wall.roughness=0.5 --set shear.inertial_number=1e-3 --set shear.displacement=0.1e-3 --set shear.residual_from=0 --set specimen.load=runs/paper/Rn0.5_I1e-3/specimen.state --set output.snapshot_peak=false --set output.snapshot_end=false --set output.vtk_interval=0.0 --quiet --output $out/$2 2>&1 | tail -1; grep -o '"shear_wall_s": [0-9.]*' $out/$2/summary.json | sed "s/^/$1 /"; }
for k in 1 2 3; do slice old old$k $OLD; slice new new$k $NEW; done
cmp $out/old1/series.csv $out/new1/series.csv && echo "series identical"
for k in 1 2 3; do $OLD bench --threads 1 --steps 2000 | sed 's/^/old /'; $NEW bench --threads 1 --steps 2000 | sed 's/^/new /'; done
PEERS="liggghts" bash bench/peers/run.sh bench/packing_5000.txt 2000 1 | sed 's/^/peer1 /'
