// A live change of the sky (CompiledWorld::with_sky, change_sky): the episode goes on under
// the new lighting exactly as an episode that had it from its reset, bit for bit, and a
// change of anything but the sky is refused.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <stdexcept>

#include "engine/env/environment.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

SceneSpec lit(const SceneSpec& base, double sun_azimuth_deg) {
  SceneSpec scene = base;
  scene.lighting.emplace();
  scene.lighting->sun_azimuth_deg = sun_azimuth_deg;
  return scene;
}

bool same_pixels(const Image8u3& a, const Image8u3& b) { return cv::norm(cv_view(a), cv_view(b), cv::NORM_INF) == 0; }

// Steps `env` `n` times with no command.
void drift(Environment& env, int n) {
  for (int i = 0; i < n; ++i) env.step(ChaserCommand{});
}

TEST(LiveSky, ChangedSkyRendersAsAnEpisodeThatHadItFromTheStart) {
  const SceneSpec base = testing::random_box_scene();
  const SceneSpec front = lit(base, 0), back = lit(base, 150);
  Environment edited(front), reference(back), unlit(base);
  edited.reset(3);
  reference.reset(3);
  unlit.reset(3);
  drift(edited, 5);
  drift(reference, 5);
  drift(unlit, 5);
  ASSERT_FALSE(same_pixels(edited.last().observation.rgb, reference.last().observation.rgb));
  // The same moment, the sky of `back`: step count and time go on.
  const StepResult& changed = edited.change_sky(back);
  EXPECT_EQ(changed.observation.step, 5);
  EXPECT_TRUE(same_pixels(changed.observation.rgb, reference.last().observation.rgb));
  EXPECT_TRUE(edited.state().lighting.sun_direction_I.isApprox(reference.state().lighting.sun_direction_I, 1e-15));
  drift(edited, 2);
  drift(reference, 2);
  EXPECT_TRUE(same_pixels(edited.last().observation.rgb, reference.last().observation.rgb));
  // Without the block: the paper's sky again.
  edited.change_sky(base);
  drift(unlit, 2);
  EXPECT_TRUE(same_pixels(edited.last().observation.rgb, unlit.last().observation.rgb));
  // The world is shared, not loaded again: the same meshes under both skies.
  EXPECT_EQ(edited.world()->target_count(), 1u);
}

TEST(LiveSky, ShadowsSwitchedOnLiveUploadTheChaserBox) {
  // A lit scene without shadows has no box; turning them on live renders as a fresh world.
  SceneSpec no_shadows = lit(testing::box_scene({0, 0, 4}), 0);
  no_shadows.lighting->shadows = false;
  const SceneSpec shadows = lit(testing::box_scene({0, 0, 4}), 0);
  Environment edited(no_shadows), reference(shadows);
  edited.reset(1);
  reference.reset(1);
  EXPECT_TRUE(same_pixels(edited.change_sky(shadows).observation.rgb, reference.last().observation.rgb));
}

TEST(LiveSky, EarthAndEclipseSwitchedOnLiveRenderAsAFreshEpisode) {
  const SceneSpec sunlit = lit(testing::box_scene({0, 0, 5}, {10, 20, 0}), 0);
  SceneSpec earth = sunlit;
  earth.lighting->earth.visible = true;
  earth.lighting->earth.nadir_I = Eigen::Vector3d(0, 0.8, 0.6);  // the Earth behind the target, below
  earth.lighting->eclipse = {.start_s = 0.1, .end_s = 10, .penumbra_s = 0};
  Environment edited(sunlit), reference(earth);
  edited.reset(2);
  reference.reset(2);
  drift(edited, 3);
  drift(reference, 3);
  const double sunlit_mean = cv::mean(cv_view(edited.last().observation.rgb))[0];
  const StepResult& changed = edited.change_sky(earth);
  EXPECT_TRUE(same_pixels(changed.observation.rgb, reference.last().observation.rgb));
  EXPECT_NE(cv::mean(cv_view(changed.observation.rgb))[0], sunlit_mean) << "the Earth's disc and the eclipse";
}

TEST(LiveSky, AnythingButTheSkyIsRefused) {
  const SceneSpec base = testing::box_scene();
  Environment env(base);
  env.reset(1);
  SceneSpec camera = base;
  camera.camera.fov_x_deg += 1;
  EXPECT_THROW(env.change_sky(camera), std::invalid_argument);
  SceneSpec sensors = base;
  sensors.sensors.camera.enabled = true;
  EXPECT_NO_THROW(env.change_sky(sensors));
  EXPECT_FALSE(same_pixels(env.last().observation.rgb, Environment(base).reset(1).observation.rgb))
      << "the camera model's noise is on from this frame";
}

}  // namespace
}  // namespace avt
