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
  return {r.info.p_C_T_m.x(), r.info.p_C_T_m.y(), r.info.p_C_T_m.z(), r.info.q_C_T.w(), r.reward, r.info.noise_factor,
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

  const CompiledWorld& world = *env.world();
  StepScratch scratch(world);
  EpisodeState state;
  reset_episode(world, state, scratch, 21);
  for (std::size_t i = 0; i < commands.size(); ++i)
    ASSERT_EQ(bits(step(world, state, scratch, commands[i])), expected[i]) << "step " << i + 1;
  EXPECT_EQ(state.step, 30);
  // The run moved and was perturbed: the comparison is not of constants.
  EXPECT_NE(expected.front().z, expected.back().z);
  EXPECT_NE(expected.front().noise, expected.back().noise);
}

TEST(FreeStep, OneStateBranchesIntoIndependentContinuations) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment env(scene);
  const CompiledWorld& world = *env.world();
  StepScratch scratch(world);
  EpisodeState root;
  reset_episode(world, root, scratch, 5);
  const ChaserCommand forward = command_from_action(5, scene.chaser), hold = command_from_action(0, scene.chaser);

  // Branch A: forward, forward. Branch B: hold, then forward. Then A again from the root. All
  // in one scratch: each branch's state tells the scratch which Bullet world to rebuild.
  EpisodeState a = root, b = root, a_again = root;
  step(world, a, scratch, forward);
  const StepBits a2 = bits(step(world, a, scratch, forward));
  step(world, b, scratch, hold);
  const StepBits b2 = bits(step(world, b, scratch, forward));
  step(world, a_again, scratch, forward);
  EXPECT_EQ(bits(step(world, a_again, scratch, forward)), a2);
  // The branches differ where the commands did: B is one forward step behind A.
  EXPECT_NE(a2.z, b2.z);
  // The root was never written.
  EXPECT_EQ(root.step, 0);
}

// A snapshot carries its frame: restoring it, here or in another environment, observes
// without drawing, and the next step draws exactly one frame.
TEST(FreeStep, RestoringASnapshotCostsNoRender) {
  const SceneSpec scene = testing::perturbed_box_scene();
  Environment a(scene);
  Environment b(a.world());
  a.reset(9);
  for (int i = 0; i < 5; ++i) a.step(command_from_action(i % kActionCount, scene.chaser));
  const EpisodeState snapshot = a.state();
  const StepBits at_snapshot = bits(a.last());
  const CompiledWorld& world = *a.world();
  const std::uint64_t draws = world.draw_count();
  EXPECT_EQ(bits(b.restore(snapshot)), at_snapshot);
  EXPECT_EQ(bits(a.restore(snapshot)), at_snapshot);
  EXPECT_EQ(world.draw_count(), draws);
  const StepBits next = bits(b.step(command_from_action(1, scene.chaser)));
  EXPECT_EQ(world.draw_count(), draws + 1);
  EXPECT_EQ(bits(a.step(command_from_action(1, scene.chaser))), next);
}

}  // namespace
}  // namespace avt
