"""The avt package against the real Gymnasium (the source copy in ../shared/third_party/gymnasium
beside the repository, which needs Debian's python3-numpy, python3-cloudpickle and
python3-typing-extensions): check_env on avt.make and on gymnasium.make of both ids, the
vector wrappers over avt.VectorEnv, and SyncVectorEnv of avt.make against avt.VectorEnv.

Skipped with a printed reason when gymnasium cannot be imported, except with
AVT_REQUIRE_GYMNASIUM=1 (set by the ctest Python.AvtPackage, so CI cannot skip it)."""
import os
import sys
import warnings

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The repository's sibling `shared/` (in CI the clone has a copy of it beside it).
GYMNASIUM_DIR = os.path.join(os.path.dirname(ROOT), "shared", "third_party", "gymnasium")
if os.path.isdir(GYMNASIUM_DIR) and GYMNASIUM_DIR not in sys.path:
    sys.path.insert(0, GYMNASIUM_DIR)

try:
    import gymnasium
    import gymnasium.vector
    import gymnasium.wrappers.vector
    from gymnasium.utils.env_checker import check_env
except ImportError as error:
    if os.environ.get("AVT_REQUIRE_GYMNASIUM") == "1":
        raise ImportError(f"AVT_REQUIRE_GYMNASIUM=1 but gymnasium does not import (looked in {GYMNASIUM_DIR} "
                          f"and on sys.path): {error}") from error
    print(f"\ntest_gymnasium: skipped, gymnasium does not import ({error}; looked in {GYMNASIUM_DIR})")
    pytest.skip(f"gymnasium does not import: {error}", allow_module_level=True)

# avt chooses its base classes and spaces when it is imported: an avt imported earlier in this
# process (by a test module collected before this one, without gymnasium) is imported again
# here, now that gymnasium imports. The compiled core _avt stays as it is.
for _name in [name for name in sys.modules if name == "avt" or (name.startswith("avt.") and name != "avt._avt")]:
    del sys.modules[_name]
import avt  # noqa: E402

SCENE = os.path.join(ROOT, "scenes", "examples", "default.json")
# Small and short, so episodes end within the test: 64 px camera, 20 steps per episode.
SMALL = {"camera": {"width_px": 64, "height_px": 64}, "episode": {"max_steps": 20}}


def clean_check_env(env):
    """check_env with every warning it gives turned into a failure."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env, skip_render_check=False)


def test_avt_uses_gymnasium_types():
    assert avt.spaces.USING_GYMNASIUM
    env = avt.make(SCENE, **SMALL)
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    vec = avt.VectorEnv(SCENE, 2, **SMALL)
    assert isinstance(vec, gymnasium.vector.VectorEnv)
    assert vec.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.NEXT_STEP
    assert vec.single_observation_space == env.observation_space
    assert vec.single_action_space == env.action_space
    assert vec.observation_space == gymnasium.vector.utils.batch_space(env.observation_space, 2)
    assert vec.action_space == gymnasium.vector.utils.batch_space(env.action_space, 2)
    vec.close()
    assert vec.closed


def test_check_env_on_avt_make():
    clean_check_env(avt.make(SCENE, **SMALL))
    clean_check_env(avt.make(SCENE, chaser={"action_space": "continuous"}, **SMALL))


@pytest.mark.parametrize("env_id", ["AVT-v0", "AVT-Continuous-v0"])
def test_check_env_through_gymnasium_make(env_id):
    env = gymnasium.make(env_id, scene_path=SCENE, **SMALL)
    clean_check_env(env.unwrapped)
    # gymnasium.make's PassiveEnvChecker checks the first reset and step of the wrapped env.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env.reset(seed=3)
        env.step(env.action_space.sample())
        env.render()
    env.close()


@pytest.mark.parametrize("env_id", ["AVT-v0", "AVT-Continuous-v0"])
def test_gymnasium_make_without_arguments_uses_the_protocol_scene(env_id):
    env = gymnasium.make(env_id)
    assert env.unwrapped.scene_path == avt.PROTOCOL_SCENE
    assert env.unwrapped.spec_info["max_steps"] == 1000  # the paper's episode length
    obs, info = env.reset(seed=0)
    assert obs["rgb"].shape == (256, 256, 3)
    env.close()


def test_empty_or_missing_scene_path_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="scene_path is empty"):
        gymnasium.make("AVT-v0", scene_path="")
    with pytest.raises(ValueError, match="no_such_scene.json"):
        avt.make("no_such_scene.json")
    with pytest.raises(ValueError, match="scene_path is empty"):
        avt.VectorEnv("", 2)


def test_record_episode_statistics_over_the_vector_env():
    vec = gymnasium.wrappers.vector.RecordEpisodeStatistics(avt.VectorEnv(SCENE, 3, **SMALL))
    vec.reset(seed=4)
    finished = []
    for _ in range(21):  # 20 steps end every episode (truncation); the 21st is the autoreset
        _, _, terminated, truncated, info = vec.step(vec.action_space.sample())
        if "episode" in info:
            finished.append(info)
    assert len(finished) >= 1
    last = finished[-1]
    ended = last["_episode"]
    assert ended.any()
    assert (last["episode"]["l"][ended] >= 1).all() and (last["episode"]["l"][ended] <= 20).all()
    assert vec.episode_count == 3
    vec.close()


def test_dict_info_to_list_and_clip_reward_over_the_vector_env():
    vec = avt.VectorEnv(SCENE, 2, **SMALL)
    wrapped = gymnasium.wrappers.vector.ClipReward(gymnasium.wrappers.vector.DictInfoToList(vec), -1.0, 0.5)
    _, infos = wrapped.reset(seed=2)
    assert isinstance(infos, list) and len(infos) == 2
    assert infos[1]["p_C_T"].shape == (3,)
    assert not any(key.startswith("_") for key in infos[0])
    _, rewards, _, _, infos = wrapped.step(np.array([0, 5]))
    assert ((rewards >= -1.0) & (rewards <= 0.5)).all()
    assert {"p_C_T", "error_m", "in_view", "collision", "step"} <= set(infos[0])
    wrapped.close()


def test_sync_vector_env_of_avt_make_equals_avt_vector_env():
    """Same seed, same actions: Gymnasium's SyncVectorEnv of four avt.make and avt.VectorEnv(4)
    give the same observations, rewards, ends and infos, through two episodes of each
    environment and the next-step autoresets between them (environment i is seeded with
    seed + i in both, and its later episodes follow the same seed stream)."""
    num_envs, seed = 4, 11
    sync = gymnasium.vector.SyncVectorEnv([lambda: avt.make(SCENE, **SMALL)] * num_envs)
    ours = avt.VectorEnv(SCENE, num_envs, **SMALL)
    assert sync.metadata["autoreset_mode"] == ours.metadata["autoreset_mode"]
    obs_a, info_a = sync.reset(seed=seed)
    obs_b, info_b = ours.reset(seed=seed)
    rng = np.random.default_rng(0)

    def same(a, b, info_a, info_b):
        np.testing.assert_array_equal(a["rgb"], b["rgb"])
        np.testing.assert_array_equal(a["depth"], b["depth"])
        for key in ("p_C_T", "error_m", "in_view", "collision", "step"):
            np.testing.assert_array_equal(info_a[key], info_b[key], err_msg=key)
            np.testing.assert_array_equal(info_a["_" + key], info_b["_" + key], err_msg="_" + key)

    same(obs_a, obs_b, info_a, info_b)
    autoresets = 0
    for _ in range(42):  # 20-step episodes: two of them and the autoresets after each
        actions = rng.integers(0, 11, num_envs)
        obs_a, reward_a, term_a, trunc_a, info_a = sync.step(actions)
        obs_b, reward_b, term_b, trunc_b, info_b = ours.step(actions)
        np.testing.assert_array_equal(reward_a, reward_b)
        np.testing.assert_array_equal(term_a, term_b)
        np.testing.assert_array_equal(trunc_a, trunc_b)
        same(obs_a, obs_b, info_a, info_b)
        autoresets += int((info_b["step"] == 0).sum())
    assert autoresets >= 2 * num_envs  # each environment went through at least two autoresets
    sync.close()
    ours.close()
