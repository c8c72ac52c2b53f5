#!/usr/bin/env bash
# Used for docs/results/bench/core_v3_old_new/run8_cpu_time_abba.txt.
# CPU time (task-clock, all threads) of `avt bench` for two binaries, alternately (ABBA), at two
# step counts, so startup cancels: per-step CPU = (t(N) - t(1)) / (N - 1) / 18 targets.
old=$1 new=$2 rounds=${3:-4} n=${4:-400}
run() { AVT_GL=osmesa perf stat -e task-clock -x, "$1" bench --json --steps "$2" --warmup 0 2>&1 >/dev/null | awk -F, '/task-clock/{print $1}'; }
for r in $(seq 1 "$rounds"); do
  order="old new"; [ $((r % 2)) = 0 ] && order="new old"
  for v in $order; do
    bin=$old; [ $v = new ] && bin=$new
    t1=$(run "$bin" 1); tn=$(run "$bin" "$n")
    echo "$r $v $t1 $tn $(echo "($tn - $t1) / ($n - 1) / 18" | bc -l)"
  done
done
