#!/usr/bin/env bash
# Whole-process start-up of the commands README "Start-up" lists: wall time and peak RSS from
# /usr/bin/time, each command run RUNS times (default 5), the median printed with every run.
# Run it on a quiet machine; the README quotes its output (docs/results/bench/startup.txt).
#   scripts/startup_times.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
avt=${AVT_BIN:-build/bin/avt}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() {
  local label=$1; shift
  local times=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$out/t" -f "%e %M" "$@" > /dev/null 2>&1
    times+=("$(cat "$out/t")")
  done
  printf '%s\n' "${times[@]}" | sort -n | awk -v label="$label" -v n="$runs" '
    { wall[NR] = $1; rss[NR] = $2; all = all " " $1 }
    END { m = int((n + 1) / 2); printf "%-62s median %.2f s, %d MB   (runs:%s)\n", label, wall[m], rss[m] / 1024, all }'
}
echo "# scripts/startup_times.sh $runs on $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the start, $(date -u +%FT%TZ)"
echo "# $(readelf -d "$avt" | grep -c NEEDED) direct and $(ldd "$avt" | wc -l) loaded shared libraries"
measure "avt --help" "$avt" --help
measure "avt scene validate scenes/examples/default.json" "$avt" scene validate scenes/examples/default.json
measure "avt run default.json --agent oracle --steps 1000 --no-video" \
  "$avt" run scenes/examples/default.json --agent oracle --steps 1000 --no-video --out "$out/run"
