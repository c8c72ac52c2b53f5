#include "engine/env/episode_state.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

std::vector<ChaserCommand> random_commands(const ChaserSpec& chaser, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<ChaserCommand> commands;
  for (int i = 0; i < count; ++i) commands.push_back(command_from_action(rng() % kActionCount, chaser));
  return commands;
}

// The bits of one step: every ground-truth number and every observed byte.
std::vector<unsigned char> bits(const StepResult& r) {
  std::vector<unsigned char> out;
  const auto add = [&](const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    out.insert(out.end(), p, p + size);
  };
  for (double v : {r.info.p_C_T_m.x(), r.info.p_C_T_m.y(), r.info.p_C_T_m.z(), r.info.q_C_T.w(), r.info.q_C_T.x(),
                   r.info.q_C_T.y(), r.info.q_C_T.z(), r.info.chaser.p_I_m.x(), r.info.chaser.v_I_mps.y(),
                   r.info.targets[0].w_I_radps.x(), r.info.noise_factor, r.info.delay_s, r.reward,
                   r.observation.time_s})
    add(&v, sizeof v);
  const int flags[] = {r.observation.step, r.info.lost_steps, r.terminated, r.truncated, r.info.in_view};
  add(flags, sizeof flags);
  const Image8u3 rgb = r.observation.rgb.clone();
  const Image32f1 depth = r.observation.depth_m.clone();
  add(rgb.data(), rgb.value_count() * sizeof(std::uint8_t));
  add(depth.data(), depth.value_count() * sizeof(float));
  return out;
}

std::vector<std::vector<unsigned char>> run_on(Environment& env, const std::vector<ChaserCommand>& commands) {
  std::vector<std::vector<unsigned char>> steps;
  for (const ChaserCommand& c : commands) steps.push_back(bits(env.step(c)));
  return steps;
}

TEST(EpisodeState, RestoringASnapshotContinuesBitForBit) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment env(scene);
  env.reset(7);
  for (const ChaserCommand& c : random_commands(scene.chaser, 25, 1)) env.step(c);
  const std::vector<unsigned char> at_snapshot = bits(env.last());
  const EpisodeState snapshot = env.state();

  const auto commands = random_commands(scene.chaser, 40, 2);
  const auto first = run_on(env, commands);
  // The snapshot is a copy: running on did not change it.
  EXPECT_EQ(bits(env.restore(snapshot)), at_snapshot);
  const auto second = run_on(env, commands);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "step " << i + 1 << " after restore";
  // And the continuation really moved: the run is not trivially constant.
  EXPECT_NE(first.front(), first.back());
}

TEST(EpisodeState, AnotherEnvironmentOnTheSameWorldContinuesTheSame) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment a(scene);
  Environment b(a.world());
  a.reset(3);
  for (const ChaserCommand& c : random_commands(scene.chaser, 10, 4)) a.step(c);
  EXPECT_EQ(bits(b.restore(a.state())), bits(a.last()));
  const auto commands = random_commands(scene.chaser, 30, 5);
  EXPECT_EQ(run_on(a, commands), run_on(b, commands));
}

TEST(EpisodeState, SharingAWorldLeavesEachEpisodeItsOwn) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment alone(scene);
  Environment a(scene);
  Environment b(a.world());
  const auto commands = random_commands(scene.chaser, 20, 6);
  alone.reset(11);
  const auto expected = run_on(alone, commands);
  a.reset(11);
  b.reset(12);
  // Interleaved steps of two episodes on one world must not disturb each other.
  for (std::size_t i = 0; i < commands.size(); ++i) {
    ASSERT_EQ(bits(a.step(commands[i])), expected[i]) << "step " << i + 1;
    b.step(commands[commands.size() - 1 - i]);
  }
}

TEST(EpisodeState, PlaceTargetPutsItWhereAsked) {
  SceneSpec scene = testing::box_scene({0, 0, 5});
  Environment env(scene);
  env.reset(0);
  const Eigen::Vector3d p_C_T(1.0, -0.5, 7.0);
  const Eigen::Quaterniond q_C_T(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()));
  const StepResult& r = env.place_target(0, p_C_T, q_C_T);
  // Bullet holds single precision: about 1e-7 relative.
  EXPECT_NEAR((r.info.p_C_T_m - p_C_T).norm(), 0, 1e-5);
  EXPECT_NEAR(r.info.q_C_T.angularDistance(q_C_T), 0, 1e-5);
  EXPECT_EQ(r.observation.step, 0);
  // The render follows: the mask's centre sits near the projection of the new centre.
  const Intrinsics& k = env.world()->intrinsics();
  const cv::Moments m = cv::moments(cv_view(r.info.mask) > 0, true);
  ASSERT_GT(m.m00, 50);
  EXPECT_NEAR(m.m10 / m.m00, k.fx * p_C_T.x() / p_C_T.z() + k.cx, 6.0);
  EXPECT_NEAR(m.m01 / m.m00, k.fy * p_C_T.y() / p_C_T.z() + k.cy, 6.0);
  // The target stays there when nothing moves (held still, chaser idle).
  const StepResult& next = env.step(command_from_action(0, scene.chaser));
  EXPECT_NEAR((next.info.p_C_T_m - p_C_T).norm(), 0, 1e-5);
}

}  // namespace
}  // namespace avt
