// A supersampled camera: the averaging itself against hand-computed block means, and the
// whole camera against a render at the larger size resized as the DQN's encoder resizes it.
#include "engine/render/supersample.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/env/vector_env.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

TEST(AverageDown, ColourAndDepthAreBlockMeansAndTheMaskIsTheCentreSample) {
  CameraImages fine;
  fine.rgb.create(4, 2);
  fine.depth_m.create(4, 2);
  fine.mask.create(4, 2);
  // Two 2 x 2 blocks: the left one's red is 0, 10, 20, 30 (mean 15), the right one's 100.
  const int red[2][4] = {{0, 10, 100, 100}, {20, 30, 100, 100}};
  const float depth[2][4] = {{0, 0, 4, 6}, {2, 2, 8, 10}};  // means 1 m and 7 m
  const int ids[2][4] = {{0, 0, 0, 0}, {0, 1, 0, 2}};        // centre (lower right) of each block
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      fine.rgb.at(y, x, 0) = static_cast<std::uint8_t>(red[y][x]);
      fine.rgb.at(y, x, 1) = 50;
      fine.rgb.at(y, x, 2) = 0;
      fine.depth_m.at(y, x) = depth[y][x];
      fine.mask.at(y, x) = static_cast<std::uint8_t>(ids[y][x]);
    }
  CameraImages out;
  average_down(fine, 2, out);
  ASSERT_EQ(out.rgb.width_px(), 2);
  ASSERT_EQ(out.rgb.height_px(), 1);
  EXPECT_EQ(out.rgb.at(0, 0, 0), 15);
  EXPECT_EQ(out.rgb.at(0, 1, 0), 100);
  EXPECT_EQ(out.rgb.at(0, 0, 1), 50);
  EXPECT_FLOAT_EQ(out.depth_m.at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(out.depth_m.at(0, 1), 7.0f);
  EXPECT_EQ(out.mask.at(0, 0), 1);
  EXPECT_EQ(out.mask.at(0, 1), 2);
  EXPECT_THROW(average_down(fine, 3, out), std::invalid_argument);
}

// 64 px at supersample 4 renders exactly the 256 px camera's frame (the intrinsics scale by a
// power of two, so the projection is the same to the bit) and averages it as cv::resize's
// INTER_AREA does: the images equal the 256 px render resized, bit for bit, over a spinning
// target's steps.
TEST(Supersample, Native64AtFourEqualsA256RenderResizedByInterArea) {
  SceneSpec big = testing::box_scene({0.3, -0.2, 5}, {10, 20, 30}, {20, 35, 15});
  SceneSpec small = big;
  small.camera.width_px = small.camera.height_px = 64;
  small.camera.supersample = 4;
  Environment reference(big), native(small);
  const ChaserCommand idle = command_from_action(0, big.chaser);
  for (int step = 0; step < 4; ++step) {
    const StepResult& a = step == 0 ? reference.reset(3) : reference.step(idle);
    const StepResult& b = step == 0 ? native.reset(3) : native.step(idle);
    ASSERT_EQ(b.observation.rgb.width_px(), 64);
    cv::Mat rgb, depth;
    cv::resize(cv_view(a.observation.rgb), rgb, cv::Size(64, 64), 0, 0, cv::INTER_AREA);
    cv::resize(cv_view(a.observation.depth_m), depth, cv::Size(64, 64), 0, 0, cv::INTER_AREA);
    EXPECT_EQ(cv::norm(rgb, cv_view(b.observation.rgb), cv::NORM_INF), 0) << "step " << step;
    EXPECT_EQ(cv::norm(depth, cv_view(b.observation.depth_m), cv::NORM_INF), 0) << "step " << step;
    // The mask is the 256 px mask's sample at each block's centre, and the box is drawn.
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) ASSERT_EQ(b.info.mask.at(y, x), a.info.mask.at(4 * y + 2, 4 * x + 2));
    EXPECT_GT(cv::countNonZero(cv_view(b.info.mask)), 100);
    // The ground truth does not depend on the render.
    EXPECT_EQ(a.info.p_C_T_m, b.info.p_C_T_m);
    EXPECT_EQ(a.reward, b.reward);
  }
}

// The batch renderer draws supersampled tiles too: each environment's frame has the observed
// size, its ground truth is the per-environment run's, and its pixels are within the batch
// renderer's usual one level.
TEST(Supersample, TheBatchRendererTilesTheLargerRender) {
  SceneSpec scene = testing::box_scene({0.3, -0.2, 5}, {10, 20, 30}, {20, 35, 15});
  scene.camera.width_px = scene.camera.height_px = 48;
  scene.camera.supersample = 2;
  VectorEnv batched(scene, 3, true), separate(scene, 3, false);
  batched.reset(5);
  separate.reset(5);
  const std::vector<ChaserCommand> idle(3, command_from_action(0, scene.chaser));
  for (int step = 0; step < 3; ++step) {
    for (int i = 0; i < 3; ++i) {
      const StepResult& a = batched.result(i);
      const StepResult& b = separate.result(i);
      ASSERT_EQ(a.observation.rgb.width_px(), 48);
      EXPECT_EQ(a.info.p_C_T_m, b.info.p_C_T_m);
      EXPECT_LE(cv::norm(cv_view(a.observation.rgb), cv_view(b.observation.rgb), cv::NORM_INF), 1);
      EXPECT_GT(cv::countNonZero(cv_view(a.info.mask)), 20);
    }
    batched.step(idle);
    separate.step(idle);
  }
}

// Without the field (supersample 1) the camera renders W x H itself: the same bits as a scene
// that never heard of the field, i.e. the render at that size with no averaging.
TEST(Supersample, OneIsTheDirectRender) {
  const SceneSpec scene = testing::box_scene({0.3, -0.2, 5}, {10, 20, 30});
  EXPECT_EQ(scene.camera.supersample, 1);
  Environment env(scene);
  const StepResult& r = env.reset(3);
  EXPECT_EQ(r.observation.rgb.width_px(), scene.camera.width_px);
  EXPECT_EQ(env.world()->render_intrinsics().fx, env.world()->intrinsics().fx);
  EXPECT_EQ(env.world()->render_intrinsics().width_px, env.world()->intrinsics().width_px);
}

}  // namespace
}  // namespace avt
