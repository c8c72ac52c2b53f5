#!/usr/bin/env bash
# Runs every libFuzzer harness of tests/fuzz over its seed corpus for SECONDS each, new inputs
# going to a scratch corpus (the committed seeds stay as they are). Prints each one's execs/s
# and corpus size; exits 1 on the first finding, leaving its crash-* file in the scratch folder.
#   scripts/fuzz.sh BUILD_DIR SECONDS [HARNESS...]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:?build folder with AVT_FUZZ=ON}; seconds=${2:?seconds per harness}; shift 2
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scene_json action_script ui_script checkpoint mesh_import)
scratch=${FUZZ_SCRATCH:-$(mktemp -d /tmp/avt_fuzz.XXXXXX)}
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
# The sanitizer runtime's own TLS bug, as in scripts/sanitize.sh.
export ASAN_OPTIONS="${ASAN_OPTIONS:-intercept_tls_get_addr=0}"
for h in "${harnesses[@]}"; do
  mkdir -p "$scratch/$h"
  log="$scratch/$h.log"
  # -timeout: an input slower than 25 s is a finding (the mesh importer's own bound is 2 s).
  if ! "$dir/bin/${h}_fuzzer" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=4096 \
      -artifact_prefix="$scratch/$h/" -print_final_stats=1 "$scratch/$h" "tests/fuzz/corpus/$h" > "$log" 2>&1; then
    echo "fuzz: $h FOUND A CRASH (log $log)"; tail -40 "$log"; exit 1
  fi
  execs=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(ls "$scratch/$h" "tests/fuzz/corpus/$h" | grep -vc ':$' || true)
  echo "fuzz: $h ok: $runs inputs in ${seconds} s, $execs execs/s, corpus $corpus files"
done
