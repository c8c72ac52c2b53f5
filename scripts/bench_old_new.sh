#!/usr/bin/env bash
# Environment steps/s of two avt binaries, measured alternately in one run on the same machine
# (these machines are shared and noisy: compare the medians of one run, not absolutes).
#   scripts/bench_old_new.sh OLD_AVT NEW_AVT [ROUNDS] > out.jsonl
# Each round runs `avt bench --json --steps 300` with OLD (its own GL default), NEW with
# AVT_GL=osmesa and NEW with its default (EGL), and prints one JSON line per run.
set -euo pipefail
old=$1 new=$2 rounds=${3:-2}
for r in $(seq 1 "$rounds"); do
  for variant in old new_osmesa new_default; do
    case $variant in
      old) out=$("$old" bench --json --steps 300) ;;
      new_osmesa) out=$(AVT_GL=osmesa "$new" bench --json --steps 300) ;;
      new_default) out=$("$new" bench --json --steps 300) ;;
    esac
    printf '{"round": %d, "binary": "%s", "bench": %s}\n' "$r" "$variant" "$(echo "$out" | tr -d '\n')"
  done
done
