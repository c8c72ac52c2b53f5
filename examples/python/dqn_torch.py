"""A small PyTorch DQN on avt.VectorEnv: learns to keep a slowly drifting satellite at r*.

Double DQN with a target network, a uniform replay of uint8 frames and an epsilon-greedy
schedule, on 32 x 32 RGB-D frames of N vector environments (next-step autoreset), rendered at
that size. It prints its progress (rate, time left, the mean return of recent episodes), then
flies its greedy policy and the random agent on the same episode seeds, and writes both with
its training curve to --out.

    PYTHONPATH=build/python python3 examples/python/dqn_torch.py [--steps N] [--num-envs N] [--out FILE]

The defaults (20,000 vector steps of 4 environments) take a few minutes on two cores. The
scene, scenes/examples/python_dqn.json, is position mode with episodes of 200 steps (its 64 px
camera is set to 32 px here); any scene with discrete actions works (--scene). With gymnasium
importable, the episode returns come from its gymnasium.wrappers.vector.RecordEpisodeStatistics
around the vector environment; without, the script adds them up itself.
"""
import argparse
import json
import os
import time

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

import avt

try:  # optional: Gymnasium's own episode statistics when it is installed
    from gymnasium.wrappers.vector import RecordEpisodeStatistics
except ImportError:
    RecordEpisodeStatistics = None

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "scenes", "examples", "python_dqn.json")
FRAME_PX = 32            # px, the network's input side; the camera renders at it (CAMERA)
# The scene's camera is set to the network's input size, so no rendered pixel is averaged away
# (a 64 px render pooled to 32 px costs four pixels for each one the network reads).
CAMERA = {"width_px": FRAME_PX, "height_px": FRAME_PX}
REWARD_SCALE = 0.1       # rewards lie in about [-20, 1]; scaled for the Huber loss


def frames(obs, far_m):
    """(N, 4, FRAME_PX, FRAME_PX) uint8: RGB and depth (0..far_m -> 0..255), pooled when the
    frames are larger (a --scene whose camera was not resized)."""
    rgb = torch.from_numpy(obs["rgb"]).permute(0, 3, 1, 2).float()
    depth = torch.from_numpy(obs["depth"]).unsqueeze(1) * (255.0 / far_m)
    stacked = torch.cat([rgb, depth], dim=1)
    pooled = F.adaptive_avg_pool2d(stacked, FRAME_PX)
    return pooled.clamp(0, 255).round().to(torch.uint8)


class QNetwork(nn.Module):
    """Two strided convolutions and a hidden layer: 11 action values from a 4-channel frame."""

    def __init__(self, actions):
        super().__init__()
        self.features = nn.Sequential(
            nn.Conv2d(4, 16, 5, stride=2), nn.ReLU(),      # 32 -> 14
            nn.Conv2d(16, 32, 3, stride=2), nn.ReLU(),     # 14 -> 6
            nn.Flatten())
        self.head = nn.Sequential(nn.Linear(32 * 6 * 6, 128), nn.ReLU(), nn.Linear(128, actions))

    def forward(self, x_uint8):
        return self.head(self.features(x_uint8.float() / 255.0))


class Replay:
    """A ring of transitions; frames stay uint8 (4 KB each at 32 px)."""

    def __init__(self, capacity, shape, rng):
        self.obs = torch.zeros((capacity, *shape), dtype=torch.uint8)
        self.next_obs = torch.zeros_like(self.obs)
        self.action = torch.zeros(capacity, dtype=torch.long)
        self.reward = torch.zeros(capacity)
        self.terminal = torch.zeros(capacity)
        self.capacity, self.size, self.cursor, self.rng = capacity, 0, 0, rng

    def add(self, obs, action, reward, next_obs, terminal):
        i = self.cursor
        self.obs[i], self.next_obs[i] = obs, next_obs
        self.action[i], self.reward[i], self.terminal[i] = int(action), float(reward), float(terminal)
        self.cursor = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, batch):
        index = torch.from_numpy(self.rng.integers(0, self.size, batch))
        return (self.obs[index], self.action[index], self.reward[index], self.next_obs[index],
                self.terminal[index])


def update(online, target, optimiser, batch, gamma):
    """One Double DQN step: the online net picks the next action, the target net values it."""
    obs, action, reward, next_obs, terminal = batch
    with torch.no_grad():
        next_action = online(next_obs).argmax(dim=1, keepdim=True)
        next_value = target(next_obs).gather(1, next_action).squeeze(1)
        goal = reward * REWARD_SCALE + gamma * (1.0 - terminal) * next_value
    value = online(obs).gather(1, action.unsqueeze(1)).squeeze(1)
    loss = F.smooth_l1_loss(value, goal)
    optimiser.zero_grad()
    loss.backward()
    nn.utils.clip_grad_norm_(online.parameters(), 10.0)
    optimiser.step()
    return float(loss)


def first_episode_returns(scene, policy, episodes, seed, far_m):
    """The return of each environment's first episode under `policy` (frames -> actions), on
    the episode seeds that reset(seed) gives: the same seeds for every policy."""
    vec = avt.VectorEnv(scene, episodes, camera=CAMERA)
    obs, _ = vec.reset(seed=seed)
    returns, finished = np.zeros(episodes), np.zeros(episodes, dtype=bool)
    while not finished.all():
        obs, reward, terminated, truncated, _ = vec.step(policy(frames(obs, far_m)))
        returns += np.where(finished, 0.0, reward)
        finished |= terminated | truncated
    vec.close()
    return returns


def format_seconds(seconds):
    minutes, seconds = divmod(int(seconds), 60)
    return f"{minutes}:{seconds:02d}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=SCENE)
    parser.add_argument("--steps", type=int, default=20000, help="vector steps (each steps every env)")
    parser.add_argument("--num-envs", type=int, default=4)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--replay", type=int, default=20000, help="transitions kept")
    parser.add_argument("--initial", type=int, default=1000, help="transitions before the first update")
    parser.add_argument("--batch", type=int, default=64)
    parser.add_argument("--lr", type=float, default=5e-4)
    parser.add_argument("--gamma", type=float, default=0.95)
    parser.add_argument("--eps-end", type=float, default=0.05)
    parser.add_argument("--eps-fraction", type=float, default=0.5, help="share of the run that anneals epsilon")
    parser.add_argument("--target-every", type=int, default=250, help="updates between target-net copies")
    parser.add_argument("--eval-episodes", type=int, default=8)
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    parser.add_argument("--log-every", type=int, default=500, help="vector steps between progress lines")
    parser.add_argument("--out", default="", help="summary JSON (curve and the final comparison)")
    parser.add_argument("--save", default="", help="where to save the network's state_dict")
    args = parser.parse_args()
    if args.steps < 1 or args.num_envs < 1 or args.eval_episodes < 1:
        parser.error("--steps, --num-envs and --eval-episodes must be positive")

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    rng = np.random.default_rng(args.seed)
    core = avt.VectorEnv(args.scene, args.num_envs, camera=CAMERA)
    if core.spec_info["action_space"] != "discrete":
        parser.error(f"{args.scene}: dqn_torch.py needs chaser.action_space \"discrete\"")
    actions, far_m, n = core.single_action_space.n, core.spec_info["far_m"], args.num_envs
    vec = RecordEpisodeStatistics(core) if RecordEpisodeStatistics is not None else core
    online, target = QNetwork(actions), QNetwork(actions)
    target.load_state_dict(online.state_dict())
    optimiser = torch.optim.Adam(online.parameters(), lr=args.lr)
    replay = Replay(args.replay, (4, FRAME_PX, FRAME_PX), rng)

    obs, _ = vec.reset(seed=args.seed)
    x = frames(obs, far_m)
    running = np.zeros(n)
    was_done = np.zeros(n, dtype=bool)   # env i ended last step: this step only resets it
    episode_returns, losses, updates = [], [], 0
    start = time.perf_counter()
    for step in range(1, args.steps + 1):
        eps = max(args.eps_end, 1.0 - (1.0 - args.eps_end) * step / max(1, args.eps_fraction * args.steps))
        with torch.no_grad():
            greedy = online(x).argmax(dim=1).numpy()
        explore = rng.random(n) < eps
        action = np.where(explore, rng.integers(0, actions, n), greedy)
        obs, reward, terminated, truncated, info = vec.step(action)
        next_x = frames(obs, far_m)
        for i in np.nonzero(~was_done)[0]:  # autoreset steps carry no transition
            replay.add(x[i], action[i], reward[i], next_x[i], terminated[i])
            running[i] += reward[i]
        done = (terminated | truncated) & ~was_done
        if "episode" in info:  # RecordEpisodeStatistics: returns of the episodes that just ended
            episode_returns += [float(r) for r in info["episode"]["r"][info["_episode"]]]
        else:
            episode_returns += [float(running[i]) for i in np.nonzero(done)[0]]
        running[done] = 0.0
        was_done, x = done, next_x

        if replay.size >= args.initial:
            losses.append(update(online, target, optimiser, replay.sample(args.batch), args.gamma))
            updates += 1
            if updates % args.target_every == 0:
                target.load_state_dict(online.state_dict())
        if step % args.log_every == 0 or step == args.steps:
            elapsed = time.perf_counter() - start
            recent = episode_returns[-20:]
            mean = f"{np.mean(recent):8.1f}" if recent else "       -"
            loss = f"{np.mean(losses[-args.log_every:]):.4f}" if losses else "-"
            print(f"step {step}/{args.steps}  {step * n / elapsed:6.0f} env steps/s  "
                  f"{format_seconds(elapsed / step * (args.steps - step))} left | episodes {len(episode_returns):4d}"
                  f"  mean return (last 20) {mean} | eps {eps:.2f}  loss {loss}", flush=True)
    vec.close()
    wall_s = time.perf_counter() - start

    # The learnt greedy policy against random, on the same fresh episode seeds.
    eval_seed = args.seed + 1_000_003
    online.eval()
    with torch.no_grad():
        learnt = first_episode_returns(args.scene, lambda f: online(f).argmax(dim=1).numpy(),
                                       args.eval_episodes, eval_seed, far_m)
    chance = np.random.default_rng(eval_seed)
    uniform = first_episode_returns(args.scene, lambda f: chance.integers(0, actions, len(f)),
                                    args.eval_episodes, eval_seed, far_m)
    quarter = max(1, len(episode_returns) // 4)
    summary = {
        "scene": args.scene, "num_envs": n, "vector_steps": args.steps, "env_steps": args.steps * n,
        "updates": updates, "wall_s": round(wall_s, 1), "episode_returns": episode_returns,
        "first_quarter_mean_return": float(np.mean(episode_returns[:quarter])) if episode_returns else None,
        "last_quarter_mean_return": float(np.mean(episode_returns[-quarter:])) if episode_returns else None,
        "greedy_eval_returns": learnt.tolist(), "random_eval_returns": uniform.tolist(),
        "greedy_eval_mean": float(learnt.mean()), "random_eval_mean": float(uniform.mean()),
    }
    print(f"training return: first quarter {summary['first_quarter_mean_return']:.1f}, "
          f"last quarter {summary['last_quarter_mean_return']:.1f} ({len(episode_returns)} episodes)")
    print(f"greedy DQN {learnt.mean():.1f} vs random {uniform.mean():.1f} "
          f"(mean return of {args.eval_episodes} episodes, the same seeds)")
    # Written under a temporary name and renamed, so an interrupted run leaves no half file.
    if args.out:
        with open(args.out + ".part", "w") as out:
            json.dump(summary, out, indent=1)
        os.replace(args.out + ".part", args.out)
    if args.save:
        torch.save(online.state_dict(), args.save + ".part")
        os.replace(args.save + ".part", args.save)


if __name__ == "__main__":
    main()
