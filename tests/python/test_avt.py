"""The avt Python package as a user drives it: the Gymnasium 1.x signatures, determinism,
continuous actions, the vector environment's autoreset, the released GIL and bad input."""
import os
import sys
import threading
import time
import unittest

import numpy as np

import avt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "scenes", "examples", "default.json")


def trajectory(env, seed, actions):
    obs, info = env.reset(seed=seed)
    values = [info["p_C_T"].copy(), obs["rgb"].sum()]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        values += [info["p_C_T"].copy(), reward, obs["depth"].sum()]
    return values


class EnvTest(unittest.TestCase):
    def test_gymnasium_signatures_and_types(self):
        env = avt.make(SCENE)
        obs, info = env.reset(seed=1)
        self.assertEqual(set(obs), {"rgb", "depth"})
        self.assertEqual((obs["rgb"].shape, obs["rgb"].dtype), ((256, 256, 3), np.uint8))
        self.assertEqual((obs["depth"].shape, obs["depth"].dtype), ((256, 256), np.float32))
        self.assertTrue(env.observation_space.contains(obs))
        for key in ("p_C_T", "in_view", "error_m", "bbox", "collision"):
            self.assertIn(key, info)
        self.assertEqual(env.action_space.n, 11)
        result = env.step(env.action_space.sample())
        self.assertEqual(len(result), 5)
        obs, reward, terminated, truncated, info = result
        self.assertIsInstance(reward, float)
        self.assertIsInstance(terminated, bool)
        self.assertIsInstance(truncated, bool)
        # The ground truth is consistent with the reward rule: +1 in view minus the error.
        self.assertAlmostEqual(reward, (1 if info["in_view"] else -5) - info["error_m"], places=9)
        self.assertEqual(env.render().shape, (384, 384, 3))
        env.close()
        with self.assertRaises(RuntimeError):
            env.step(0)

    def test_observations_stay_valid_after_the_next_step(self):
        env = avt.make(SCENE)
        obs, _ = env.reset(seed=2)
        kept = obs["rgb"].copy()
        env.step(5)
        np.testing.assert_array_equal(obs["rgb"], kept)

    def test_dropping_an_environment_leaves_the_others_rendering(self):
        # GL names are per context: an environment freed while another's context was current
        # once deleted that one's framebuffer, and its next frames came out black.
        a = avt.make(SCENE)
        expected, _ = a.reset(seed=1)
        expected = expected["rgb"].copy()
        b = avt.make(SCENE)
        del a
        obs, _ = b.reset(seed=1)
        self.assertGreater(obs["rgb"].max(), 0)
        np.testing.assert_array_equal(obs["rgb"], expected)

    def test_same_seed_same_trajectory(self):
        actions = [1, 5, 5, 0, 3, 10, 2]
        a, b = avt.make(SCENE), avt.make(SCENE)
        first = trajectory(a, 11, actions)
        for x, y in zip(first, trajectory(b, 11, actions)):
            np.testing.assert_array_equal(x, y)
        self.assertFalse(np.array_equal(first[0], trajectory(a, 12, actions)[0]))
        # reset() without a seed goes on from the seeded stream, the same way each time.
        a.reset(seed=5)
        b.reset(seed=5)
        np.testing.assert_array_equal(a.reset()[1]["p_C_T"], b.reset()[1]["p_C_T"])

    def test_sensor_models_are_seeded_and_leave_the_ground_truth_alone(self):
        sensors = {"camera": {"enabled": True}, "depth": {"enabled": True}}
        plain, a, b = avt.make(SCENE), avt.make(SCENE, sensors=sensors), avt.make(SCENE, sensors=sensors)
        plain_obs, plain_info = plain.reset(seed=3)
        a_obs, a_info = a.reset(seed=3)
        b_obs, _ = b.reset(seed=3)
        np.testing.assert_array_equal(plain_info["p_C_T"], a_info["p_C_T"])
        np.testing.assert_array_equal(a_obs["rgb"], b_obs["rgb"])  # the same seed, the same noise
        np.testing.assert_array_equal(a_obs["depth"], b_obs["depth"])
        self.assertFalse(np.array_equal(plain_obs["rgb"], a_obs["rgb"]))
        # A sensed depth is 0 (no return) or near the rendered one, never a return from nothing.
        self.assertTrue(((a_obs["depth"] == 0) | (plain_obs["depth"] > 0)).all())
        returned = a_obs["depth"] > 0
        self.assertGreater(returned.sum(), 0)
        error = a_obs["depth"][returned] - plain_obs["depth"][returned]
        self.assertLess(np.abs(error).max(), 1.0)

    def test_continuous_actions_scale_the_actuator_bound(self):
        env = avt.make(SCENE, chaser={"actuator": "position", "action_space": "continuous"},
                       targets=[{"model": "satellite_03", "initial": {"random": False, "p_C_T_m": [0, 0, 5]}}])
        self.assertEqual(env.action_space.shape, (3,))
        np.testing.assert_array_equal(env.action_space.low, -1)
        _, info = env.reset(seed=0)
        # +0.5 of the 0.5 m step along x moves the chaser 0.25 m: the still target moves -0.25 m in C.
        _, _, _, _, after = env.step(np.array([0.5, 0.0, 0.0]))
        self.assertAlmostEqual(after["p_C_T"][0] - info["p_C_T"][0], -0.25, places=4)
        with self.assertRaises(ValueError):
            env.step([0.0, 0.0])
        with self.assertRaises(ValueError):
            env.step([np.nan, 0, 0])

    def test_a_controlled_chaser_takes_three_more_numbers_that_turn_the_camera(self):
        env = avt.make(SCENE, chaser={"action_space": "continuous", "attitude": "controlled"},
                       targets=[{"model": "satellite_03", "initial": {"random": False, "p_C_T_m": [0, 0, 5]}}])
        self.assertEqual(env.action_space.shape, (6,))
        _, info = env.reset(seed=0)
        self.assertAlmostEqual(info["pointing_error_deg"], 0.0, places=6)
        # Yaw right (+y of C) for 2 s: the target on the axis moves left in the image (-x of C).
        for _ in range(20):
            _, _, _, _, info = env.step(np.array([0, 0, 0, 0, 1.0, 0]))
        self.assertLess(info["p_C_T"][0], -0.05)
        self.assertGreater(info["pointing_error_deg"], 0.5)
        with self.assertRaises(ValueError):
            env.step([0.0, 0.0, 0.0])  # three numbers are not enough for a turning chaser

    def test_bad_input_raises_with_the_clis_message(self):
        with self.assertRaises(ValueError) as error:
            avt.make(os.path.join(ROOT, "no_such_scene.json"))
        self.assertIn("no_such_scene.json", str(error.exception))
        with self.assertRaises(ValueError) as error:
            avt.make(SCENE, chaser={"actuator": "warp"})
        self.assertIn("$.chaser.actuator", str(error.exception))
        with self.assertRaises(TypeError):
            avt.make(SCENE, chaser={"actuator": object()})
        env = avt.make(SCENE)
        env.reset(seed=0)
        with self.assertRaises(ValueError):
            env.step(11)
        with self.assertRaises(TypeError):
            env.step(2.5)
        with self.assertRaises(ValueError):
            env.reset(seed=-1)


class SoakTest(unittest.TestCase):
    def test_no_leak_over_ten_thousand_steps(self):
        import resource
        env = avt.make(SCENE, episode={"max_steps": 500})
        env.reset(seed=0)

        def run(steps):
            for _ in range(steps):
                obs, reward, terminated, truncated, info = env.step(0)
                if terminated or truncated:
                    env.reset()

        run(1000)  # warm-up: buffers, caches, the allocator's arenas
        before_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        run(10000)
        grown_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before_kb
        # One observation is 0.45 MB; a leak of one per step would be 4.5 GB.
        self.assertLess(grown_kb, 20 * 1024, f"peak RSS grew by {grown_kb} KB over 10,000 steps")


class SpacesTest(unittest.TestCase):
    def test_spaces_sample_contain_and_seed(self):
        d = avt.spaces.Discrete(11)
        d.seed(3)
        first = [d.sample() for _ in range(20)]
        d.seed(3)
        self.assertEqual(first, [d.sample() for _ in range(20)])
        self.assertTrue(all(d.contains(x) for x in first))
        self.assertFalse(d.contains(11))
        box = avt.spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.assertTrue(box.contains(box.sample()))
        self.assertFalse(box.contains(np.array([0, 0, 2], dtype=np.float32)))


class VectorEnvTest(unittest.TestCase):
    def test_batched_arrays_and_next_step_autoreset(self):
        vec = avt.VectorEnv(SCENE, 3, episode={"max_steps": 3})
        obs, infos = vec.reset(seed=9)
        self.assertEqual(obs["rgb"].shape, (3, 256, 256, 3))
        self.assertEqual(obs["depth"].shape, (3, 256, 256))
        self.assertEqual(infos["p_C_T"].shape, (3, 3))
        # Gymnasium's AutoresetMode.NEXT_STEP when gymnasium imports, else the string.
        self.assertIn(getattr(vec.metadata["autoreset_mode"], "value", vec.metadata["autoreset_mode"]),
                      ("next_step", "NextStep"))
        for _ in range(3):
            obs, rewards, terminated, truncated, infos = vec.step([0, 0, 0])
        self.assertTrue(truncated.all())
        obs, rewards, terminated, truncated, infos = vec.step([5, 5, 5])  # the autoreset step
        np.testing.assert_array_equal(rewards, 0)
        np.testing.assert_array_equal(infos["step"], 0)
        self.assertFalse(terminated.any() or truncated.any())
        # Environment i's second episode is a single environment reset with its episode seed.
        single = avt.make(SCENE, episode={"max_steps": 3})
        _, info = single.reset(seed=avt._avt.episode_seed(9, 1, 1))
        self.assertEqual(avt._avt.episode_seed(9, 1, 0), 10)  # Gymnasium's s + i
        np.testing.assert_array_equal(infos["p_C_T"][1], info["p_C_T"])

    def test_four_vector_envs_are_exactly_four_single_envs(self):
        vec = avt.VectorEnv(SCENE, 4)
        obs, _ = vec.reset(seed=13)
        singles = [avt.make(SCENE) for _ in range(4)]
        single_obs = [env.reset(seed=avt._avt.episode_seed(13, i, 0))[0] for i, env in enumerate(singles)]
        actions = [[1, 2, 3, 4], [5, 5, 6, 6], [7, 8, 9, 10]]
        for step in range(len(actions) + 1):
            for i in range(4):
                np.testing.assert_array_equal(obs["rgb"][i], single_obs[i]["rgb"])
                np.testing.assert_array_equal(obs["depth"][i], single_obs[i]["depth"])
            if step == len(actions):
                break
            obs, rewards, _, _, _ = vec.step(actions[step])
            results = [env.step(a) for env, a in zip(singles, actions[step])]
            single_obs = [r[0] for r in results]
            np.testing.assert_array_equal(rewards, [r[1] for r in results])

    def test_vector_env_equals_a_list_of_single_envs_reset_with_seed_plus_i(self):
        # What Gymnasium's SyncVectorEnv over avt.make does, without Gymnasium: environment i
        # is reset with s + i, and after its episode ends it resets itself with no seed (next
        # step autoreset), going on from its own seed stream.
        n, s = 4, 21
        vec = avt.VectorEnv(SCENE, n, episode={"max_steps": 3})
        singles = [avt.make(SCENE, episode={"max_steps": 3}) for _ in range(n)]
        obs, infos = vec.reset(seed=s)
        single = [env.reset(seed=s + i) for i, env in enumerate(singles)]
        ended, resets = [False] * n, 0
        for step in range(8):  # through two autoresets
            for i in range(n):
                np.testing.assert_array_equal(obs["rgb"][i], single[i][0]["rgb"])
                np.testing.assert_array_equal(infos["p_C_T"][i], single[i][-1]["p_C_T"])
            actions = [(step + i) % 11 for i in range(n)]
            obs, rewards, terminated, truncated, infos = vec.step(actions)
            for i, env in enumerate(singles):
                if ended[i]:
                    o, info = env.reset()
                    single[i] = (o, 0.0, False, False, info)
                    resets += 1
                else:
                    single[i] = env.step(actions[i])
                ended[i] = single[i][2] or single[i][3]
                self.assertEqual(rewards[i], single[i][1])
                self.assertEqual(truncated[i], single[i][3])
        self.assertEqual(resets, 2 * n)  # every environment went into its third episode

    def test_the_batch_renderer_gives_the_same_physics_and_rewards(self):
        # One tiled framebuffer for the four cameras: the ground truth and rewards are exactly
        # the per-environment ones, the colours within one level, the depth within a millimetre.
        tiled, separate = avt.VectorEnv(SCENE, 4, batch_render=True), avt.VectorEnv(SCENE, 4)
        a, info_a = tiled.reset(seed=5)
        b, info_b = separate.reset(seed=5)
        for actions in ([1, 2, 3, 4], [0, 5, 6, 7], [8, 9, 10, 0]):
            np.testing.assert_array_equal(info_a["p_C_T"], info_b["p_C_T"])
            self.assertLessEqual(np.abs(a["rgb"].astype(int) - b["rgb"].astype(int)).max(), 1)
            self.assertLessEqual(np.abs(a["depth"] - b["depth"]).max(), 1e-3)
            self.assertGreater((a["depth"] > 0).sum(), 100)
            a, reward_a, _, _, info_a = tiled.step(actions)
            b, reward_b, _, _, info_b = separate.step(actions)
            np.testing.assert_array_equal(reward_a, reward_b)
        with self.assertRaises(TypeError):
            avt.VectorEnv(SCENE, 2, batch_render="yes")

    def test_same_seed_same_batch_and_bad_actions(self):
        a, b = avt.VectorEnv(SCENE, 2), avt.VectorEnv(SCENE, 2)
        a.reset(seed=4)
        b.reset(seed=4)
        for actions in ([1, 2], [5, 6], [7, 0]):
            np.testing.assert_array_equal(a.step(actions)[0]["rgb"], b.step(actions)[0]["rgb"])
        with self.assertRaises(ValueError):
            a.step([1])
        with self.assertRaises(ValueError):
            avt.VectorEnv(SCENE, 0)

    def test_the_gil_is_released_while_cpp_steps(self):
        # With a 100 s switch interval the counter thread can only run while C++ has let go
        # (its sleep(0) hands the GIL back at once when the main thread wants it).
        vec = avt.VectorEnv(SCENE, 4)
        vec.reset(seed=0)
        counter, stop = [0], threading.Event()

        def count():
            while not stop.is_set():
                counter[0] += 1
                time.sleep(0)

        old = sys.getswitchinterval()
        sys.setswitchinterval(100)
        thread = threading.Thread(target=count)
        thread.start()
        try:
            before = counter[0]
            for _ in range(5):
                vec.step([0, 0, 0, 0])
            during = counter[0] - before
        finally:
            stop.set()
            sys.setswitchinterval(old)
            thread.join()
        self.assertGreater(during, 0)


class AgentsTest(unittest.TestCase):
    def test_our_agents_act_on_python_observations(self):
        # PBVS's PID commands any force up to the bound: a continuous action.
        env = avt.make(SCENE, chaser={"action_space": "continuous"})
        agent = avt.load_agent("pbvs:kcf", SCENE)
        obs, _ = env.reset(seed=3)
        agent.reset(obs)
        for _ in range(10):
            action = agent.act(obs)
            self.assertTrue(env.action_space.contains(action), action)
            obs, *_ = env.step(action)
        position = os.path.join(ROOT, "scenes", "examples", "demo_dqn.json")
        dqn = avt.load_agent("dqn:" + os.path.join(ROOT, "assets", "models", "convnet_rgbd.avtdqn"), position)
        obs, _ = avt.make(position).reset(seed=1)
        dqn.reset(obs)
        self.assertIn(dqn.act(obs), range(11))
        self.assertEqual(len(dqn.q_values()), 11)
        # The shipped DRLAVT is an ensemble file: the mean of its two members' Q values.
        members = [os.path.join(ROOT, "assets", "models", f) for f in ("convnet_rgbd.avtdqn", "convnet_rgbd_previous.avtdqn")]
        single = [avt.load_agent("dqn:" + m, position) for m in members]
        ensemble = avt.load_agent("dqn:" + os.path.join(ROOT, "assets", "models", "convnet_rgbd_ensemble.json"), position)
        for agent in single + [ensemble]:
            agent.reset(obs)
            agent.act(obs)
        mean = [(a + b) / 2 for a, b in zip(single[0].q_values(), single[1].q_values())]
        self.assertEqual(len(ensemble.q_values()), 11)
        for got, want in zip(ensemble.q_values(), mean):
            self.assertAlmostEqual(got, want, places=4)
        with self.assertRaises(ValueError):
            avt.load_agent("oracle", SCENE)  # reads the ground truth
        with self.assertRaises(ValueError):
            avt.load_agent("no_such_agent", SCENE)

    def test_evaluate_runs_the_cli_protocol_for_specs_and_callables(self):
        options = dict(split="eval", targets="asteroid_05,capsule_03", repeats=2, seed=0, actuator="force",
                       max_steps=30)
        by_spec = avt.evaluate("idle", **options)
        by_callable = avt.evaluate(lambda obs: 0, **options)  # the same policy, written in Python
        self.assertEqual(by_spec["overall"]["episodes"], 4)
        for key in ("ael", "aer"):
            self.assertEqual(by_spec["overall"][key], by_callable["overall"][key])
            self.assertEqual(by_spec["per_target"]["capsule_03"][key], by_callable["per_target"]["capsule_03"][key])
        self.assertLessEqual(by_spec["overall"]["ael"], 30)
        import signal
        self.assertIs(signal.getsignal(signal.SIGINT), signal.default_int_handler)  # Python's Ctrl-C is back
        with self.assertRaises(ValueError):
            avt.evaluate(lambda obs: 99, **options)
        with self.assertRaises(ValueError):
            avt.evaluate("idle", **dict(options, repeats=0))


class ExampleTest(unittest.TestCase):
    def test_the_random_agent_example_runs(self):
        import subprocess
        example = os.path.join(ROOT, "examples", "python", "random_agent.py")
        result = subprocess.run([sys.executable, example, "--steps", "40", "--num-envs", "2"],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("single env: 40 steps", result.stdout)
        self.assertIn("vector env x2", result.stdout)

    def test_the_evaluate_example_runs_and_its_servo_beats_random(self):
        import subprocess
        example = os.path.join(ROOT, "examples", "python", "evaluate.py")
        result = subprocess.run([sys.executable, example, "--repeats", "1", "--targets", "asteroid_05,rocket_03",
                                 "--max-steps", "100"], capture_output=True, text=True, timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = {line[:24].strip(): line[24:].split() for line in result.stdout.splitlines()[1:]}
        servo, rand = float(rows["python depth servo"][1]), float(rows["random"][1])
        self.assertGreater(servo, rand, result.stdout)

    def test_the_torch_dqn_example_learns_and_beats_random(self):
        # A short run of the PyTorch DQN: its training return rises, and its greedy policy beats
        # random on the same fresh episode seeds (step counts, not time: no speed dependence).
        import json
        import subprocess
        import tempfile
        example = os.path.join(ROOT, "examples", "python", "dqn_torch.py")
        with tempfile.TemporaryDirectory() as folder:
            out = os.path.join(folder, "summary.json")
            result = subprocess.run([sys.executable, example, "--steps", "1500", "--log-every", "500",
                                     "--out", out], capture_output=True, text=True, timeout=900)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("env steps/s", result.stdout)
            self.assertIn("left", result.stdout)
            with open(out) as f:
                summary = json.load(f)
        self.assertEqual(summary["env_steps"], 6000)
        self.assertGreater(summary["last_quarter_mean_return"], summary["first_quarter_mean_return"] + 100,
                           result.stdout)
        self.assertGreater(summary["greedy_eval_mean"], summary["random_eval_mean"] + 150, result.stdout)


if __name__ == "__main__":
    unittest.main()
