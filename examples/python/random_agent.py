"""A random agent on the default scene through the Gymnasium API, then a vector environment.

    PYTHONPATH=build/python python3 examples/python/random_agent.py [--steps N]
"""
import argparse
import os
import time

import numpy as np

import avt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "scenes", "examples", "default.json")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=300, help="steps of the single environment")
    parser.add_argument("--num-envs", type=int, default=4, help="environments of the vector run")
    args = parser.parse_args()

    env = avt.make(SCENE)
    env.action_space.seed(0)
    obs, info = env.reset(seed=1)
    episode_return, episodes, start = 0.0, 0, time.perf_counter()
    for step in range(args.steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        episode_return += reward
        if terminated or truncated:
            episodes += 1
            print(f"episode {episodes}: {info['step']} steps, return {episode_return:.1f}")
            episode_return = 0.0
            obs, info = env.reset()
    rate = args.steps / (time.perf_counter() - start)
    print(f"single env: {args.steps} steps at {rate:.0f} steps/s; last error {info['error_m']:.2f} m, "
          f"in view {info['in_view']}")
    env.close()

    vec = avt.VectorEnv(SCENE, args.num_envs)
    obs, infos = vec.reset(seed=1)
    vec.action_space.seed(0)
    start = time.perf_counter()
    returns = np.zeros(args.num_envs)
    for _ in range(args.steps // args.num_envs):
        obs, rewards, terminated, truncated, infos = vec.step(vec.action_space.sample())
        returns += rewards
    rate = args.num_envs * (args.steps // args.num_envs) / (time.perf_counter() - start)
    print(f"vector env x{args.num_envs}: {rate:.0f} steps/s, batch rgb {obs['rgb'].shape}, "
          f"mean return {returns.mean():.1f}")
    vec.close()


if __name__ == "__main__":
    main()
