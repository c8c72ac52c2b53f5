"""The held-out protocol of paper Table 2 on a policy written in Python, beside our agents.

The policy is a depth-only servo in position mode: it finds the target's pixels in the depth
image, estimates its centre in the camera frame with the pinhole model (paper Eq. 4), and takes
the discrete action that shrinks the largest component of the error to r* = (0, 0, 5) m.

    PYTHONPATH=build/python python3 examples/python/evaluate.py [--repeats R] [--targets a,b] [--max-steps N]
"""
import argparse
import math

import numpy as np

import avt

FOV_DEG = 60.0            # the camera of scenes/experiments/base.json
R_STAR = np.array([0.0, 0.0, 5.0])
DEADBAND_M = 0.25         # half of the 0.5 m position step
# Action per axis and sign of the error (target minus r*): moving the chaser by +d shifts the
# target by -d in C, so a target too far along +x asks for action 1 (+x), and so on.
ACTIONS = {(0, 1): 1, (0, -1): 2, (1, 1): 3, (1, -1): 4, (2, 1): 5, (2, -1): 6}


def depth_servo(obs):
    depth = obs["depth"]
    seen = depth > 0
    if not seen.any():
        return 0
    h, w = depth.shape
    f = (w / 2) / math.tan(math.radians(FOV_DEG) / 2)
    v, u = np.nonzero(seen)
    z = float(np.median(depth[seen]))
    p_C_T = np.array([(u.mean() - w / 2) * z / f, (v.mean() - h / 2) * z / f, z])
    error = p_C_T - R_STAR
    axis = int(np.argmax(np.abs(error)))
    if abs(error[axis]) < DEADBAND_M:
        return 0
    return ACTIONS[(axis, 1 if error[axis] > 0 else -1)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--targets", default="", help="comma list of models (default: the 6 held-out ones)")
    parser.add_argument("--max-steps", type=int, default=0, help="0: the scene's 1000")
    args = parser.parse_args()
    protocol = dict(split="eval", targets=args.targets, repeats=args.repeats, seed=0, actuator="position",
                    max_steps=args.max_steps)
    print(f"{'agent':<24}{'AEL':>9}{'AER':>10}")
    for name, agent in (("python depth servo", depth_servo), ("random", "random")):
        summary = avt.evaluate(agent, **protocol)
        overall = summary["overall"]
        print(f"{name:<24}{overall['ael']:9.1f}{overall['aer']:10.1f}")


if __name__ == "__main__":
    main()
