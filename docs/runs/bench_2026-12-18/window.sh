#!/bin/bash
# The figures docs/performance.md opens with (Session 2026-12-18), on a quiet machine,
# libgomp's default wait policy (a lone run): the size curve (tools/bench/scaling.py);
# two interleaved rounds, on the benchmark packing and the generated 10^4-10^6 ones,
# of sandwall (1 thread, 2 threads; at 10^6 also with the force rows cached; 50
# warm-up steps there, 200 below) and LIGGGHTS (1 and 2 ranks); then the profile of
# the 10^6 step with the force rows cached and streamed.
cd "$(dirname "$0")/../../.."
out=docs/runs/bench_2026-12-18
B=build/release/sandwall
P3=bench/packing_5000.txt
P4=runs/bench/packing_10000_seed1_v3.txt
P5=runs/bench/packing_100000_seed1_v3.txt
P6=runs/bench/packing_1000000_seed1_v3.txt
for n in 1000 10000 100000 1000000; do $B bench --generate $n --cache runs/bench --steps 1 > /dev/null; done
/usr/bin/python3 tools/bench/scaling.py $B $out/scaling --cache runs/bench --repeats 3 > $out/scaling.log 2>&1
for round in 1 2; do
  for spec in "$P3 2000 200" "$P4 2000 200" "$P5 300 200" "$P6 100 50"; do
    set -- $spec
    w="--warmup $3"
    echo "round $round packing $1 steps $2"
    $B bench --packing $1 --threads 1 --steps $2 $w | sed 's/^/sw1 /'
    $B bench --packing $1 --threads 2 --steps $2 $w | sed 's/^/sw2 /'
    if [ "$1" = "$P6" ]; then
      $B bench --packing $1 --threads 1 --steps $2 $w --force-rows cached | sed 's/^/sw1cached /'
      $B bench --packing $1 --threads 2 --steps $2 $w --force-rows cached | sed 's/^/sw2cached /'
    fi
    PEERS="liggghts" bash bench/peers/run.sh $1 $2 1 | sed 's/^/peer1 /'
    PEERS="liggghts" bash bench/peers/run.sh $1 $2 2 | sed 's/^/peer2 /'
  done
done
for rows in cached streamed; do
  data=$(mktemp)
  perf record -q -e cpu-clock -o $data $B bench --packing $P6 --threads 1 --steps 100 --warmup 50 --force-rows $rows > /dev/null 2>&1
  echo "profile 10^6, 1 thread, force rows $rows"
  perf report -i $data --no-children --sort symbol 2>/dev/null | grep -v '^#' | grep -v '^$' | head -8 | cut -c1-120
  rm -f $data
done
