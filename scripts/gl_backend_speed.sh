#!/usr/bin/env bash
# Steps/s and CPU time per step of one avt.make environment (the paper's protocol scene,
# RGB-D 256x256, idle action) through each headless GL backend, alternated ROUNDS times so
# that both see the same machine load. Output: docs/results/bench/gl_backends.txt.
#   scripts/gl_backend_speed.sh [ROUNDS] [STEPS]     (from the repository root, after a build)
set -euo pipefail
rounds=${1:-3}
steps=${2:-600}
export PYTHONPATH=build/python
for round in $(seq 1 "$rounds"); do
  for backend in egl osmesa; do
    AVT_GL=$backend /usr/bin/python3 - "$backend" "$round" "$steps" <<'PY'
import sys, time
import avt
backend, round_, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
env = avt.make()
env.reset(seed=0)
for _ in range(30):  # warm-up: shaders compiled, buffers sized
    env.step(0)
wall, cpu = time.perf_counter(), time.process_time()
for _ in range(steps):
    env.step(0)
wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
print(f"round {round_} {backend:6s} {steps / wall:7.0f} steps/s  {1e3 * cpu / steps:.3f} CPU ms/step (all threads)")
PY
  done
done
