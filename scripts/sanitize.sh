#!/usr/bin/env bash
# The sanitizer build: clang with AddressSanitizer and UndefinedBehaviorSanitizer (any UB is
# fatal), in build-sanitize, with the libFuzzer harnesses beside the tests.
#   scripts/sanitize.sh all    every test module (make test-sanitize)
#   scripts/sanitize.sh core   the engine and agent tests, then a 60 s fuzz smoke (make test, CI)
#   scripts/sanitize.sh build-only   the fuzzers only (make fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
scope=${1:-all}
dir=${SANITIZE_BUILD_DIR:-build-sanitize}
jobs=${JOBS:-$(nproc)}
CC=clang CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAVT_FUZZ=ON -DAVT_WERROR=ON \
  -DAVT_BUILD_ASSET_GENERATOR=OFF -DAVT_UNITY=OFF > "$dir.configure.log" || { cat "$dir.configure.log"; exit 1; }
# Third-party code is not ours to fix; each suppression in this file says why it is there.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
# intercept_tls_get_addr=0 works around a bug of the sanitizer runtime itself (clang 14's, as
# up to LLVM 16): its __tls_get_addr interceptor takes a dynamic TLS block that happens to start
# 16 bytes past a page boundary for a pre-2.25 glibc header and reads two words before it as
# the block's bounds, so LeakSanitizer's stop-the-world tracer dies at exit with "Tracer caught
# signal 11" (google/sanitizers#1353, the Mudlet#9809 analysis). It hit `avt train` children,
# whose LibTorch threads use dynamic TLS, now and then. It cannot hide a leak: without the
# interceptor, dynamic TLS blocks are no longer roots of the leak check, which could only add
# reports.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_odr_violation=0:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if [ "$scope" = build-only ]; then
  cmake --build "$dir" -j"$jobs" --target avt_fuzzers
elif [ "$scope" = core ]; then
  cmake --build "$dir" -j"$jobs" --target engine_tests agents_tests avt_torch avt_fuzzers
  (cd "$dir" && ctest --output-on-failure -j"$jobs" -L 'engine|agents')
  scripts/fuzz.sh "$dir" 12
else
  cmake --build "$dir" -j"$jobs"
  (cd "$dir" && ctest --output-on-failure -j"$jobs")
fi
