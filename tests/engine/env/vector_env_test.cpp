#include "engine/env/vector_env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/input_error.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

// Short episodes, so autoreset happens within a few steps.
SceneSpec short_scene() {
  SceneSpec scene = testing::random_box_scene();
  scene.episode.max_steps = 4;
  return scene;
}

TEST(VectorEnv, EachEnvironmentMatchesASingleOneWithItsEpisodeSeed) {
  const SceneSpec scene = short_scene();
  VectorEnv vec(scene, 3);
  vec.reset(42);
  Environment single(scene);
  const std::vector<ChaserCommand> idle(3, command_from_action(5, scene.chaser));
  for (int i = 0; i < 3; ++i) {
    const StepResult& expected = single.reset(VectorEnv::episode_seed(42, i, 0));
    EXPECT_EQ(vec.result(i).info.p_C_T_m, expected.info.p_C_T_m) << "env " << i;
  }
  // The three start in different places.
  EXPECT_NE(vec.result(0).info.p_C_T_m, vec.result(1).info.p_C_T_m);
}

// Gymnasium's vector environments seed environment i of reset(seed=s) with s + i; ours do
// too, so avt.VectorEnv equals a SyncVectorEnv of avt.make (tests/python says so as well).
TEST(VectorEnv, EnvironmentIStartsFromSeedPlusIAndGoesOnWithItsStream) {
  const SceneSpec scene = short_scene();
  VectorEnv vec(scene, 4);
  vec.reset(100);
  for (int i = 0; i < 4; ++i) {
    Environment single(scene);
    EXPECT_EQ(vec.result(i).info.p_C_T_m, single.reset(100 + i).info.p_C_T_m) << "env " << i;
    EXPECT_EQ(VectorEnv::episode_seed(100, i, 0), 100u + i);
    EXPECT_EQ(VectorEnv::episode_seed(100, i, 1), stream_seed(100 + i, 1));
  }
  // The later episodes of neighbouring environments do not coincide.
  EXPECT_NE(stream_seed(100, 1), stream_seed(101, 1));
  EXPECT_NE(stream_seed(100, 2), stream_seed(101, 1));
}

TEST(VectorEnv, NextStepAutoresetReportsTheNewEpisodeWithZeroReward) {
  const SceneSpec scene = short_scene();
  VectorEnv vec(scene, 2);
  vec.reset(7);
  const std::vector<ChaserCommand> idle(2, command_from_action(0, scene.chaser));
  for (int step = 1; step <= 4; ++step) vec.step(idle);
  ASSERT_TRUE(vec.result(0).truncated);  // max_steps = 4
  ASSERT_TRUE(vec.result(1).truncated);
  vec.step(idle);  // the autoreset step: the command is ignored
  Environment single(scene);
  const StepResult& fresh = single.reset(VectorEnv::episode_seed(7, 1, 1));
  EXPECT_EQ(vec.result(1).observation.step, 0);
  EXPECT_EQ(vec.result(1).reward, 0);
  EXPECT_FALSE(vec.result(1).truncated || vec.result(1).terminated);
  EXPECT_EQ(vec.result(1).info.p_C_T_m, fresh.info.p_C_T_m);
  vec.step(idle);
  EXPECT_EQ(vec.result(0).observation.step, 1);  // stepping again
}

TEST(VectorEnv, SameSeedGivesTheSameBatch) {
  const SceneSpec scene = short_scene();
  VectorEnv a(scene, 2), b(scene, 2);
  a.reset(3);
  b.reset(3);
  const std::vector<ChaserCommand> push(2, command_from_action(1, scene.chaser));
  for (int step = 0; step < 9; ++step) {
    a.step(push);
    b.step(push);
    for (int i = 0; i < 2; ++i) ASSERT_EQ(a.result(i).info.p_C_T_m, b.result(i).info.p_C_T_m) << step;
  }
  EXPECT_THROW(a.step({}), InputError);
  EXPECT_THROW(VectorEnv(scene, 0), InputError);
}

// The batch renderer (one tiled framebuffer, one read-back) against one render per
// environment, over an autoreset so both the step and the reset paths are covered. Physics,
// rewards and masks agree exactly; a tile's window offset changes llvmpipe's interpolation
// rounding, so colours may differ by one level and depth by float rounding.
TEST(VectorEnv, BatchRenderingMatchesOneRenderPerEnvironment) {
  SceneSpec scene = short_scene();
  scene.targets[0].initial.w_T_degps = {20, 30, 10};
  VectorEnv batched(scene, 5, true), separate(scene, 5, false);
  batched.reset(21);
  separate.reset(21);
  const std::vector<ChaserCommand> push(5, command_from_action(3, scene.chaser));
  double rgb_difference = 0, depth_difference_m = 0, mask_difference = 0;
  for (int step = 0; step <= 6; ++step) {
    for (int i = 0; i < 5; ++i) {
      const StepResult& a = batched.result(i);
      const StepResult& b = separate.result(i);
      ASSERT_EQ(a.info.p_C_T_m, b.info.p_C_T_m);
      ASSERT_EQ(a.reward, b.reward);
      ASSERT_TRUE(a.observation.rgb.is_packed());
      rgb_difference = std::max(rgb_difference, cv::norm(cv_view(a.observation.rgb), cv_view(b.observation.rgb), cv::NORM_INF));
      depth_difference_m =
          std::max(depth_difference_m, cv::norm(cv_view(a.observation.depth_m), cv_view(b.observation.depth_m), cv::NORM_INF));
      mask_difference = std::max(mask_difference, cv::norm(cv_view(a.info.mask), cv_view(b.info.mask), cv::NORM_INF));
    }
    batched.step(push);
    separate.step(push);
  }
  std::printf("largest difference: rgb %.0f levels, depth %.3g m, mask %.0f\n", rgb_difference, depth_difference_m,
              mask_difference);
  EXPECT_LE(rgb_difference, 1);
  EXPECT_LE(depth_difference_m, 1e-3);
  EXPECT_EQ(mask_difference, 0);
  // The frames are not empty: the target is drawn.
  EXPECT_GT(cv::countNonZero(cv_view(batched.result(0).info.mask)), 100);
}

// Without the batch renderer each environment is exactly a single Environment, images too.
TEST(VectorEnv, PerEnvironmentRenderingIsExactlyASingleEnvironment) {
  const SceneSpec scene = short_scene();
  VectorEnv vec(scene, 4, false);
  vec.reset(5);
  std::vector<std::unique_ptr<Environment>> singles;
  for (int i = 0; i < 4; ++i) {
    singles.push_back(std::make_unique<Environment>(scene));
    singles.back()->reset(VectorEnv::episode_seed(5, i, 0));
  }
  const std::vector<ChaserCommand> push(4, command_from_action(7, scene.chaser));
  for (int step = 0; step < 3; ++step) {
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(cv::norm(cv_view(vec.result(i).observation.rgb), cv_view(singles[i]->last().observation.rgb), cv::NORM_INF), 0);
      ASSERT_EQ(cv::norm(cv_view(vec.result(i).observation.depth_m), cv_view(singles[i]->last().observation.depth_m), cv::NORM_INF), 0);
      ASSERT_EQ(vec.result(i).reward, singles[i]->last().reward);
    }
    vec.step(push);
    for (auto& single : singles) single->step(push[0]);
  }
}

// Every environment's pose, reward and image sums over 9 steps (through autoresets), with
// OpenCV's pool at `threads`.
std::vector<double> run_values(const SceneSpec& scene, int threads, bool batch) {
  cv::setNumThreads(threads);
  VectorEnv vec(scene, 6, batch);
  vec.reset(11);
  std::vector<double> values;
  for (int step = 0; step < 9; ++step) {
    std::vector<ChaserCommand> commands;
    for (int i = 0; i < 6; ++i) commands.push_back(command_from_action((step + i) % 11, scene.chaser));
    vec.step(commands);
    for (int i = 0; i < 6; ++i) {
      const StepResult& r = vec.result(i);
      const cv::Scalar rgb = cv::sum(cv_view(r.observation.rgb));
      values.insert(values.end(), {r.info.p_C_T_m.x(), r.info.p_C_T_m.y(), r.info.p_C_T_m.z(), r.reward, rgb[0],
                                   rgb[1], rgb[2], cv::sum(cv_view(r.observation.depth_m))[0]});
    }
  }
  return values;
}

// One thread and two give the same bits, images included, in both rendering modes.
void expect_thread_count_changes_nothing(const SceneSpec& scene) {
  const int threads_before = cv::getNumThreads();
  for (const bool batch : {false, true})
    EXPECT_EQ(run_values(scene, 1, batch), run_values(scene, 2, batch))
        << (batch ? "batch renderer" : "one render per environment");
  cv::setNumThreads(threads_before);
}

// Physics and the post-render work run on OpenCV's thread pool.
TEST(VectorEnv, TheThreadCountChangesNothing) {
  SceneSpec scene = short_scene();
  scene.targets[0].initial.w_T_degps = {20, 30, 10};
  expect_thread_count_changes_nothing(scene);
}

// A randomised sky (sun, irradiance, Earth drawn per episode on their own stream) too: the
// same seed gives the same frames whatever the thread count.
TEST(VectorEnv, RandomisedLightingIsTheSameWhateverTheThreadCount) {
  SceneSpec scene = short_scene();
  scene.randomisation.lighting.emplace();
  scene.randomisation.lighting->irradiance_min = 0.5;
  scene.randomisation.lighting->irradiance_max = 1.5;
  scene.randomisation.lighting->earth_visible_probability = 0.5;
  expect_thread_count_changes_nothing(scene);
}

}  // namespace
}  // namespace avt
