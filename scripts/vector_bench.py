#!/usr/bin/python3
"""Python side of `avt bench --vector`: one avt.make against the default avt.VectorEnv, as a
new user would call them, alternated in one run.

    PYTHONPATH=build/python scripts/vector_bench.py [--resolution 84] [--envs 16] [--rounds 5]

Both run the paper's protocol scene (the package's default) with the camera at the given
size, the idle action every step and Gymnasium's autoreset. Each round measures the single
environment, then the vector, so a change of load on a shared machine hits both alike. The
primary figure is the process CPU time per environment step (time.process_time: every
thread, llvmpipe's and the thread pool's included); wall-clock steps/s is given beside it.
Prints one JSON object: every round and the medians.
"""
import argparse
import json
import os
import statistics
import time

import numpy as np

import avt


def measure(step, steps_per_call, calls):
    """Wall steps/s and CPU microseconds per environment step over `calls` calls of step()."""
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(calls):
        step()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    steps = steps_per_call * calls
    return {"steps_per_s": steps / wall, "cpu_us_per_step": 1e6 * cpu / steps}


def single_round(camera, steps, warmup):
    env = avt.make(camera=camera)
    env.reset(seed=1)

    def step():
        _, _, terminated, truncated, _ = env.step(0)
        if terminated or truncated:
            env.reset()

    for _ in range(warmup):
        step()
    rate = measure(step, 1, steps)
    env.close()
    return rate


def vector_round(camera, n, steps, warmup):
    vec = avt.VectorEnv(None, n, camera=camera)  # the default settings
    vec.reset(seed=1)
    idle = np.zeros(n, dtype=np.int64)

    def step():
        vec.step(idle)

    for _ in range(warmup):
        step()
    rate = measure(step, n, max(10, steps // n))
    vec.close()
    return rate


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--resolution", type=int, default=84, help="camera width and height (px)")
    parser.add_argument("--envs", type=int, default=16, help="environments in the VectorEnv")
    parser.add_argument("--rounds", type=int, default=5, help="alternated rounds; medians are reported")
    parser.add_argument("--steps", type=int, default=1600, help="environment steps measured per round and side")
    parser.add_argument("--warmup", type=int, default=20, help="unmeasured steps (batches) first")
    args = parser.parse_args()
    camera = {"width_px": args.resolution, "height_px": args.resolution}
    rounds = []
    for _ in range(args.rounds):
        one = single_round(camera, args.steps, args.warmup)
        vec = vector_round(camera, args.envs, args.steps, args.warmup)
        rounds.append({"single": one, "vector": vec})

    def med(side, key):
        return statistics.median(r[side][key] for r in rounds)

    summary = {
        "single_steps_per_s": med("single", "steps_per_s"),
        "vector_steps_per_s": med("vector", "steps_per_s"),
        "single_cpu_us_per_step": med("single", "cpu_us_per_step"),
        "vector_cpu_us_per_step": med("vector", "cpu_us_per_step"),
    }
    # Ratios per round first, then their median: a round's two sides share its load.
    summary["vector_over_single_steps"] = statistics.median(
        r["vector"]["steps_per_s"] / r["single"]["steps_per_s"] for r in rounds)
    summary["vector_over_single_cpu"] = statistics.median(
        r["vector"]["cpu_us_per_step"] / r["single"]["cpu_us_per_step"] for r in rounds)
    print(json.dumps({"resolution_px": args.resolution, "envs": args.envs, "cpu_count": os.cpu_count(),
                      "load_average": os.getloadavg(), "rounds": rounds, "median": summary}, indent=2))


if __name__ == "__main__":
    main()
