"""AVT Studio from Python: active visual tracking of a non-cooperative space object with the
Gymnasium 1.x API.

    import avt
    env = avt.make("scenes/examples/default.json", chaser={"actuator": "position"})
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

`obs` is {"rgb": uint8 H x W x 3, "depth": float32 H x W in metres}; `info` holds the ground
truth (p_C_T, in_view, error_m, bbox, collision), never part of the observation. Keyword
arguments of make() are scene sections merged into the file (a JSON merge patch), validated
as the CLI validates them: bad input raises ValueError naming the file and field.
"""
import json
import os

import numpy as np

from . import _avt
from . import spaces

__all__ = ["make", "Env", "VectorEnv", "register", "spaces", "load_agent", "evaluate"]

ACTION_COUNT = 11

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym
    import gymnasium.vector as _gym_vector
    _EnvBase = _gym.Env
    _VectorEnvBase = _gym_vector.VectorEnv
    _NEXT_STEP = _gym_vector.AutoresetMode.NEXT_STEP
except ImportError:  # pragma: no cover
    _gym = None
    _EnvBase = object
    _VectorEnvBase = object
    _NEXT_STEP = "next_step"

# The scene avt.make() and gymnasium.make("AVT-v0") use when given none: the paper's protocol
# (scenes/experiments/base.json, copied into the package by python/CMakeLists.txt), unless
# $AVT_DEFAULT_SCENE names another.
PROTOCOL_SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes", "paper_protocol.json")


def _overrides_json(overrides):
    try:
        return json.dumps(overrides)
    except TypeError as error:
        raise TypeError(f"avt.make overrides must be JSON-like scene sections: {error}") from None


def _seed_stream(seed):
    """Seeds of the episodes after reset(seed): Gymnasium's reset(seed=None) goes on from the
    last seed rather than repeating it. Episode k is the engine's stream_seed(seed, k), the
    derivation avt.VectorEnv and the studio use too, so environment i of a VectorEnv reset
    with s runs the episodes of an avt.make reset with s + i."""
    first = int(np.random.SeedSequence().entropy % 2**63) if seed is None else int(seed)
    k = 1
    while True:
        yield _avt.stream_seed(first, k)
        k += 1


def _scene_file(scene_path):
    """The scene file to open: the default one for None, else the path, which must name a
    file (a ValueError naming it otherwise, rather than the core's message about an empty
    name)."""
    if scene_path is None:
        scene_path = os.environ.get("AVT_DEFAULT_SCENE") or PROTOCOL_SCENE
    path = os.fspath(scene_path)
    if not path:
        raise ValueError("scene_path is empty: give a scene file, or leave scene_path out for the paper's "
                         f"protocol scene ({PROTOCOL_SCENE})")
    if not os.path.isfile(path):
        raise ValueError(f"scene_path {path!r}: no such scene file")
    return path


def _vector_info(info, num_envs):
    """Gymnasium's vector form of info: each key paired with a mask `_key` of the
    environments that report it (here every one, every step)."""
    for key in list(info):
        info["_" + key] = np.ones(num_envs, dtype=np.bool_)
    return info


def _check_seed(seed):
    if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
        raise ValueError(f"seed must be a non-negative int or None (got {seed!r})")


def _spaces_for(spec):
    h, w, far = spec["height"], spec["width"], spec["far_m"]
    observation = spaces.Dict({
        "rgb": spaces.Box(0, 255, (h, w, 3), np.uint8),
        "depth": spaces.Box(0.0, far, (h, w), np.float32),
    })
    if spec["action_space"] == "continuous":
        # Translation in B, then (chaser.attitude "controlled") the camera's turn in C.
        action = spaces.Box(-1.0, 1.0, (spec.get("action_size", 3),), np.float32)
    else:
        action = spaces.Discrete(ACTION_COUNT)
    return observation, action


class _SeededCore:
    """What Env and VectorEnv share: the C++ core, Gymnasium's seeding of reset, and close."""

    def _reset_core(self, seed):
        self._check_open()
        _check_seed(seed)
        if seed is not None or self._seeds is None:
            self._seeds = _seed_stream(seed)
        return self._core.reset(next(self._seeds) if seed is None else int(seed))

    def close(self):
        self._closed = True
        self._core = None

    def _check_open(self):
        if getattr(self, "_closed", False):
            raise RuntimeError("the environment is closed")


class Env(_SeededCore, _EnvBase):
    """One environment (avt.make). Actions: an int in 0..10, or, with the scene's
    chaser.action_space "continuous", three numbers in [-1, 1] scaling the actuator's bound
    (six when chaser.attitude is "controlled": then the turn of the camera, engine/env/action_set.h)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scene_path=None, render_mode="rgb_array", **overrides):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be 'rgb_array' or None (got {render_mode!r})")
        self.scene_path = _scene_file(scene_path)
        self._core = _avt.Env(self.scene_path, _overrides_json(overrides))
        self.render_mode = render_mode
        self.spec_info = self._core.spec()
        self.observation_space, self.action_space = _spaces_for(self.spec_info)
        self.metadata = dict(Env.metadata, render_fps=round(1.0 / self.spec_info["control_period_s"]))
        self._seeds = None
        self._closed = False

    def reset(self, *, seed=None, options=None):
        if _gym is not None and seed is not None:
            _EnvBase.reset(self, seed=seed)  # gymnasium's own np_random
        return self._reset_core(seed)

    def step(self, action):
        self._check_open()
        return self._core.step(action)

    def render(self):
        self._check_open()
        return self._core.render() if self.render_mode == "rgb_array" else None


class VectorEnv(_SeededCore, _VectorEnvBase):
    """num_envs environments sharing one compiled world (meshes and GPU buffers once), stepped
    in C++ without the GIL. Batched numpy arrays carry a leading N axis. Autoreset follows
    Gymnasium 1.x's next-step mode: after env i ends, the next step() resets it, ignores its
    action and returns its first observation with reward 0, terminated and truncated False.
    Episode seeds derive from the reset seed alone (avt._avt.episode_seed), so a run is the
    same whatever the thread count.

    batch_render=True draws the N cameras into tiles of one framebuffer with one read-back:
    faster for large N (README, "Vector environments"), with the same physics, rewards and
    masks, but colours may differ by one level from a single environment's.

    With gymnasium importable it is a gymnasium.vector.VectorEnv (metadata["autoreset_mode"]
    is AutoresetMode.NEXT_STEP, info keys come with their `_key` masks), so Gymnasium's vector
    wrappers take it; without, the same attributes with avt's own spaces."""

    metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}
    render_mode = None

    def __init__(self, scene_path=None, num_envs=1, batch_render=False, **overrides):
        if not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int (got {num_envs!r})")
        if not isinstance(batch_render, bool):
            raise TypeError(f"batch_render must be a bool (got {batch_render!r})")
        self.scene_path = _scene_file(scene_path)
        self._core = _avt.VectorEnv(self.scene_path, int(num_envs), _overrides_json(overrides), batch_render)
        self.num_envs = int(num_envs)
        self.spec_info = self._core.spec()
        self.single_observation_space, self.single_action_space = _spaces_for(self.spec_info)
        h, w, far = self.spec_info["height"], self.spec_info["width"], self.spec_info["far_m"]
        n = self.num_envs
        self.observation_space = spaces.Dict({
            "rgb": spaces.Box(0, 255, (n, h, w, 3), np.uint8),
            "depth": spaces.Box(0.0, far, (n, h, w), np.float32),
        })
        if self.spec_info["action_space"] == "continuous":
            self.action_space = spaces.Box(-1.0, 1.0, (n, self.spec_info.get("action_size", 3)), np.float32)
        else:
            self.action_space = spaces.MultiDiscrete(np.full(n, ACTION_COUNT))
        self._seeds = None
        self._closed = False
        self.closed = False  # gymnasium.vector.VectorEnv's flag, kept beside ours

    def reset(self, *, seed=None, options=None):
        if _gym is not None and seed is not None:
            self._np_random, self._np_random_seed = _gym.utils.seeding.np_random(seed)  # as gymnasium's own
        obs, info = self._reset_core(seed)
        return obs, _vector_info(info, self.num_envs)

    def step(self, actions):
        self._check_open()
        if self.spec_info["action_space"] == "discrete":
            actions = [int(a) if isinstance(a, (int, np.integer)) else a for a in np.asarray(actions).tolist()]
        else:
            actions = np.asarray(actions, dtype=np.float64)
        obs, rewards, terminated, truncated, info = self._core.step(actions)
        return obs, rewards, terminated, truncated, _vector_info(info, self.num_envs)

    def close(self, **kwargs):
        _SeededCore.close(self)
        self.closed = True


def make(scene_path=None, **overrides):
    """An Env for a scene file (default: the paper's protocol scene, PROTOCOL_SCENE); keyword
    arguments are scene sections merged into it, e.g.
    make(path, chaser={"actuator": "position", "action_space": "continuous"})."""
    env = Env(scene_path, **overrides)
    if _gym is not None:
        # The spec gymnasium.make would give, so Gymnasium's tools (check_env's render-mode
        # check, spec.make) can build the same environment again.
        env_id = "AVT-Continuous-v0" if env.spec_info["action_space"] == "continuous" else "AVT-v0"
        env.spec = _gym.envs.registration.EnvSpec(id=env_id, entry_point="avt:Env",
                                                  kwargs={"scene_path": env.scene_path, **overrides})
    return env


_BASE_SCENE = os.path.join(_avt.source_dir, "scenes", "experiments", "base.json")


class Agent:
    """One of AVT Studio's agents (avt.load_agent): reset(obs) at an episode's start, then
    act(obs) -> action for each observation of an avt.Env built on the same scene."""

    def __init__(self, spec, scene_path):
        self._core = _avt.Agent(spec, os.fspath(scene_path))
        self.spec = spec
        self.name = self._core.name
        self._episodes = 0

    def reset(self, obs=None, seed=None):
        self._core.reset(self._episodes if seed is None else int(seed))
        self._episodes += 1

    def act(self, obs):
        return self._core.act(obs)

    def q_values(self):
        """The DQN's 11 action values of the last act (empty for other agents)."""
        return list(self._core.q_values())


def load_agent(spec, scene_path):
    """An agent by its CLI spec ("random", "pbvs:kcf", "pbvs:csrt", "dqn:PATH", ...) for the
    scene it will fly in. act() gives a discrete action (0..10), or for agents whose commands
    are not one of them (PBVS's PID) the continuous action u / bound in [-1, 1]^3, which a scene
    with chaser={"action_space": "continuous"} takes. Oracles read the ground truth and run
    only through evaluate()."""
    return Agent(spec, scene_path)


def evaluate(agent, split="eval", repeats=20, seed=0, actuator="position", perturb="none", targets="",
             scene=None, max_steps=0, out=None):
    """The `avt eval` protocol (fixed seeds, one-shot, per target x repeat) on an agent: a CLI
    spec string, an avt.Agent, or a Python callable obs -> action. Returns the summary.json of
    `avt eval` as a dict (AEL and AER overall and per target); the files go to `out` (default:
    a temporary folder, removed afterwards)."""
    import tempfile
    if isinstance(agent, Agent):
        agent, label = agent.spec, agent.spec
    elif isinstance(agent, str):
        label = agent
    elif callable(agent):
        label = "python:" + getattr(agent, "__name__", type(agent).__name__)
    else:
        raise TypeError("agent must be a spec string, an avt.Agent or a callable obs -> action")
    if not isinstance(repeats, int) or repeats < 1:
        raise ValueError(f"repeats must be a positive int (got {repeats!r})")
    _check_seed(seed)
    scene = os.fspath(scene) if scene is not None else _BASE_SCENE
    with tempfile.TemporaryDirectory(prefix="avt_evaluate_") as temporary:
        return _avt.evaluate(agent, split, targets, repeats, int(seed), actuator, perturb, scene, int(max_steps),
                             os.fspath(out) if out is not None else temporary, label)


def register():
    """Registers AVT-v0 (discrete) and AVT-Continuous-v0 with gymnasium, when it is present
    (done on import; calling it again changes nothing). Both take scene_path= (default:
    $AVT_DEFAULT_SCENE, else the paper's protocol scene) and scene-section overrides."""
    if _gym is None:
        raise ImportError("avt.register() needs gymnasium; avt.make() works without it")
    # scene_path=None: the default is chosen when an environment is made, not at import.
    if "AVT-v0" not in _gym.registry:
        _gym.register(id="AVT-v0", entry_point="avt:Env", kwargs={"scene_path": None})
    if "AVT-Continuous-v0" not in _gym.registry:
        _gym.register(id="AVT-Continuous-v0", entry_point="avt:Env",
                      kwargs={"scene_path": None, "chaser": {"action_space": "continuous"}})


if _gym is not None:  # pragma: no cover - depends on the machine
    register()
