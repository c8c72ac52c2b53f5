#!/usr/bin/env bash
# Screens the snapshots of training runs with scripts/screen_candidates.sh, stage 2 for all.
#   scripts/screen_runs.sh OUT STRIDE FIRST RUN_DIR|LABEL=MODEL...
# A LABEL=MODEL argument is a fixed candidate, such as the shipped model competing as incumbent.
# Candidates: each run's snapshots (RUN_DIR/models/epNNNN.avtdqn) every STRIDE episodes from
# episode FIRST on, and its last snapshot once the run has ended. A run has ended when `avt train`
# has written RUN_DIR/summary.json, which it does only after its last episode and validation;
# the console log cannot tell, since its first line already names the run.
# WATCH=1 screens while the runs train: it rescreens once a minute (finished evaluations are
# skipped) and stops after the last run has ended and its last snapshot has been screened.
# AER_FLOOR and AVT_BIN pass through to scripts/screen_candidates.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?output folder}; stride=${2:?episodes between candidates}; first=${3:?first episode}; shift 3
[ "$#" -gt 0 ] || { echo "screen_runs.sh: no run folder given" >&2; exit 2; }

candidates() {  # prints LABEL=MODEL for every candidate present now
  local run name last episode file
  for run in "$@"; do
    case "$run" in *=*) echo "$run"; continue ;; esac
    name=$(basename "$run"); last=""
    [ -f "$run/summary.json" ] && last=$(ls "$run/models" | tail -n 1)  # ls sorts, and epNNNN names sort by episode
    for file in "$run"/models/ep*.avtdqn; do
      [ -f "$file" ] || continue
      episode=$((10#$(basename "$file" .avtdqn | sed 's/^ep//')))
      if [ "$episode" -ge "$first" ] && { [ $(((episode - first) % stride)) -eq 0 ] || [ "$(basename "$file")" = "$last" ]; }; then
        echo "${name}_$(basename "$file" .avtdqn)=$file"
      fi
    done
  done
}
all_ended() { local run; for run in "$@"; do case "$run" in *=*) ;; *) [ -f "$run/summary.json" ] || return 1 ;; esac; done; }

while true; do
  ended=0; all_ended "$@" && ended=1  # read before the snapshots, so a last one is never missed
  mapfile -t found < <(candidates "$@")
  [ "${#found[@]}" -gt 0 ] && scripts/screen_candidates.sh "$out" 1000000 "${found[@]}"
  [ "${WATCH:-0}" = 1 ] && [ "$ended" = 0 ] || break
  sleep 60
done
