#!/usr/bin/env bash
# Environment steps/s of two avt binaries, measured alternately in one run on the same machine
# (these machines are shared and noisy: compare the medians of one run, not absolutes).
#   scripts/bench_old_new.sh OLD_AVT NEW_AVT [ROUNDS] > out.jsonl
# Each round runs `avt bench --json $BENCH_ARGS` (default `--steps 300`; e.g.
# BENCH_ARGS="--lighting full --steps 200" for the sky) with OLD (its own GL default), NEW with
# AVT_GL=osmesa and NEW with its default (EGL), and prints one JSON line per run.
set -euo pipefail
old=$1 new=$2 rounds=${3:-2}
read -r -a args <<< "${BENCH_ARGS:---steps 300}"
for r in $(seq 1 "$rounds"); do
  for variant in old new_osmesa new_default; do
    case $variant in
      old) out=$("$old" bench --json "${args[@]}") ;;
      new_osmesa) out=$(AVT_GL=osmesa "$new" bench --json "${args[@]}") ;;
      new_default) out=$("$new" bench --json "${args[@]}") ;;
    esac
    printf '{"round": %d, "binary": "%s", "bench": %s}\n' "$r" "$variant" "$(echo "$out" | tr -d '\n')"
  done
done
