#include "engine/env/step.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

// What a step gave: ground truth, outcome and a checksum of the observed images.
struct StepBits {
  double x, y, z, qw, reward, noise, delay, rgb_sum, depth_sum;
  int step, lost, terminated, truncated;
  bool operator==(const StepBits&) const = default;
};

StepBits bits(const StepResult& r) {
  return {r.info.p_C_T.x(), r.info.p_C_T.y(), r.info.p_C_T.z(), r.info.q_C_T.w(), r.reward, r.info.noise_factor,
          r.info.delay_s, cv::sum(cv_view(r.observation.rgb))[0] + cv::sum(cv_view(r.observation.rgb))[2], cv::sum(cv_view(r.observation.depth_m))[0],
          r.observation.step, r.info.lost_steps, r.terminated, r.truncated};
}

TEST(FreeStep, FollowsEnvironmentStepBitForBit) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment env(scene);
  std::mt19937 rng(3);
  std::vector<ChaserCommand> commands;
  for (int i = 0; i < 30; ++i) commands.push_back(command_from_action(rng() % kActionCount, scene.chaser));

  env.reset(21);
  std::vector<StepBits> expected;
  for (const ChaserCommand& c : commands) expected.push_back(bits(env.step(c)));

  EpisodeState state = reset_state(env.compiled_world(), 21);
  for (std::size_t i = 0; i < commands.size(); ++i)
    ASSERT_EQ(bits(step(env.compiled_world(), state, commands[i])), expected[i]) << "step " << i + 1;
  EXPECT_EQ(state.step, 30);
  // The run moved and was perturbed: the comparison is not of constants.
  EXPECT_NE(expected.front().z, expected.back().z);
  EXPECT_NE(expected.front().noise, expected.back().noise);
}

TEST(FreeStep, OneStateBranchesIntoIndependentContinuations) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment env(scene);
  const auto world = env.compiled_world();
  const EpisodeState root = reset_state(world, 5);
  const ChaserCommand forward = command_from_action(5, scene.chaser), hold = command_from_action(0, scene.chaser);

  // Branch A: forward, forward. Branch B: hold, then forward. Then A again from the root.
  EpisodeState a = root, b = root, a_again = root;
  step(world, a, forward);
  const StepBits a2 = bits(step(world, a, forward));
  step(world, b, hold);
  const StepBits b2 = bits(step(world, b, forward));
  step(world, a_again, forward);
  EXPECT_EQ(bits(step(world, a_again, forward)), a2);
  // The branches differ where the commands did: B is one forward step behind A.
  EXPECT_NE(a2.z, b2.z);
  // The root was never written.
  EXPECT_EQ(root.step, 0);
}

}  // namespace
}  // namespace avt
