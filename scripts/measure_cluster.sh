#!/usr/bin/env bash
# Measures `avt experiment table2 --quick` unsharded, and as 1 and 3 shards under a local
# single-node Slurm (tests/app/eval/local_slurm.sh), plus the peak RSS of each kind of task.
# Output: the figures of docs/cluster.md. Usage: scripts/measure_cluster.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
W=${1:-$(mktemp -d)}
mkdir -p "$W"
avt=$PWD/build/bin/avt
bash tests/app/eval/local_slurm.sh start "$W/slurm" >/dev/null
trap 'bash tests/app/eval/local_slurm.sh stop "$W/slurm"' EXIT
. "$W/slurm/env"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
wall() {  # wall seconds of a command
  local t0 t1
  t0=$(date +%s.%N); "$@" >"$W/last.log" 2>&1; t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
echo "unsharded, no Slurm:   $(wall "$avt" experiment table2 --quick --out "$W/plain") s"
echo "--slurm --shards 1:    $(wall "$avt" experiment table2 --quick --slurm --shards 1 --wait --out "$W/one") s"
echo "--slurm --shards 3:    $(wall "$avt" experiment table2 --quick --slurm --shards 3 --wait --out "$W/three") s"
grep -h '"shard"' -A1 "$W/three/summary.json" | tr -d ' \n' | sed 's/},{/}\n{/g; s/$/\n/' | sed 's/^/  per shard: /' | tail -n +1
# Peak RSS of one evaluation shard of each agent kind, of a merge and of a short training.
rss() { /usr/bin/time -f '%M' "$@" 2>&1 >/dev/null | tail -n 1; }
echo "peak RSS, eval shard (DQN row):  $(rss "$avt" eval --agent dqn:assets/models/convnet_rgbd.avtdqn --actuator position --quick --shard 1/3 --out "$W/rss_dqn") kB"
echo "peak RSS, eval shard (CSRT row): $(rss "$avt" eval --agent pbvs:csrt --quick --max-steps 100 --shard 1/3 --out "$W/rss_csrt") kB"
echo "peak RSS, merge of table2 quick: $(rss "$avt" experiment table2 --quick --merge --out "$W/three") kB"
echo "peak RSS, training (4 quick episodes, replay 50,000): $(rss "$avt" train --net convnet --input rgbd --episodes 4 --initial 2000 --eval-every 0 --max-steps 300 --threads 1 --out "$W/rss_train") kB"
