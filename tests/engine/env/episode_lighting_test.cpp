// A scene's `lighting` block in the environment: the sun's placement from the line of sight,
// the eclipse's dimming to the ambient and albedo level, the Earth's lit fraction, and the
// randomisation's own stream (same seed, same sky; no other draw moves; the thread count:
// tests/engine/env/vector_env_test.cpp).
#include "engine/env/episode_lighting.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/env/environment.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

TEST(EpisodeLighting, AzimuthAndElevationPlaceTheSunAboutTheLineOfSight) {
  const Eigen::Isometry3d T_I_C = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d target(0, 0, 5);
  // Front-lit: the light travels along the line of sight.
  EXPECT_TRUE(sun_direction_from_line_of_sight(T_I_C, target, 0, 0).isApprox(Eigen::Vector3d(0, 0, 1)));
  // Back-lit: towards the camera.
  EXPECT_TRUE(sun_direction_from_line_of_sight(T_I_C, target, 180, 0).isApprox(Eigen::Vector3d(0, 0, -1)));
  // Sun on the image's right: the light travels to -x.
  EXPECT_TRUE(sun_direction_from_line_of_sight(T_I_C, target, 90, 0).isApprox(Eigen::Vector3d(-1, 0, 0)));
  // Sun overhead in the image (-y of C): the light travels down the image, +y.
  EXPECT_TRUE(sun_direction_from_line_of_sight(T_I_C, target, 0, 90).isApprox(Eigen::Vector3d(0, 1, 0)));
  // The line of sight, not the optical axis, is the reference.
  const Eigen::Vector3d off_axis(3, 0, 3);
  EXPECT_TRUE(sun_direction_from_line_of_sight(T_I_C, off_axis, 0, 0).isApprox(off_axis.normalized()));
}

TEST(EpisodeLighting, AnglesOfADirectionInvertThePlacement) {
  const Eigen::Isometry3d T_I_C(Eigen::Translation3d(0, 0, 0.25) * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d target(0.5, -1, 6);
  for (const auto& [az, el] : {std::pair{0.0, 0.0}, std::pair{-24.0, 17.0}, std::pair{150.0, 35.0}, std::pair{-120.0, -60.0}}) {
    const SunAngles a = sun_angles_from_line_of_sight(T_I_C, target, sun_direction_from_line_of_sight(T_I_C, target, az, el));
    EXPECT_NEAR(a.azimuth_deg, az, 1e-9);
    EXPECT_NEAR(a.elevation_deg, el, 1e-9);
  }
  // Straight behind the target: azimuth 180.
  EXPECT_NEAR(sun_angles_from_line_of_sight(Eigen::Isometry3d::Identity(), {0, 0, 5}, {0, 0, -1}).azimuth_deg, 180, 1e-9);
}

TEST(EpisodeLighting, EclipseFactorRampsOverThePenumbra) {
  EclipseSpec e;
  e.start_s = 10;
  e.end_s = 40;
  e.penumbra_s = 4;
  EXPECT_EQ(eclipse_sun_factor(e, 0), 1.0);
  EXPECT_EQ(eclipse_sun_factor(e, 6), 1.0);
  EXPECT_DOUBLE_EQ(eclipse_sun_factor(e, 7), 0.75);
  EXPECT_EQ(eclipse_sun_factor(e, 10), 0.0);
  EXPECT_EQ(eclipse_sun_factor(e, 25), 0.0);
  EXPECT_DOUBLE_EQ(eclipse_sun_factor(e, 41), 0.25);
  EXPECT_EQ(eclipse_sun_factor(e, 44), 1.0);
  EXPECT_EQ(eclipse_sun_factor(EclipseSpec{}, 0), 1.0);  // start == end: no eclipse
}

TEST(EpisodeLighting, EarthLitFractionFollowsThePhaseAngle) {
  const Eigen::Vector3d nadir(0, 1, 0);
  EXPECT_DOUBLE_EQ(earth_lit_fraction(nadir, {0, 1, 0}), 1.0);   // sun behind the chaser: full Earth
  EXPECT_DOUBLE_EQ(earth_lit_fraction(nadir, {0, -1, 0}), 0.0);  // sun behind the Earth: new Earth
  EXPECT_NEAR(earth_lit_fraction(nadir, {1, 0, 0}), 0.5, 1e-12); // quadrature: half
}

SceneSpec lit_box_scene() {
  SceneSpec scene = testing::box_scene({0, 0, 5}, {10, 20, 0});
  scene.lighting.emplace();
  scene.lighting->irradiance = 0.6;  // no channel clips
  scene.lighting->ambient = 0.05;
  scene.lighting->earth.visible = true;
  // The Earth behind the chaser and below: its light reaches the faces the camera sees.
  scene.lighting->earth.nadir_I = Eigen::Vector3d(0.3, 0.5, -0.8).normalized();
  return scene;
}

double target_mean(const StepResult& r) { return cv::mean(cv_view(r.observation.rgb), cv_view(r.info.mask) == 1)[0]; }

// Inside the eclipse the frame equals the one with no sun at all (ambient + Earth light); in the
// penumbra it ramps linearly between that and full sun.
TEST(EpisodeLighting, EclipseDimsTheTargetToAmbientAndAlbedo) {
  SceneSpec eclipsed = lit_box_scene();
  eclipsed.lighting->eclipse = {.start_s = 0.35, .end_s = 0.65, .penumbra_s = 0.2};
  // The sun off for the whole episode, with and without the Earth.
  SceneSpec no_sun = lit_box_scene();
  no_sun.lighting->eclipse = {.start_s = 0, .end_s = 1000, .penumbra_s = 0};
  SceneSpec starlight = no_sun;
  starlight.lighting->earth.visible = false;
  SceneSpec full = lit_box_scene();
  Environment env(eclipsed), dark(no_sun), ambient_only(starlight), sunlit(full);
  const ChaserCommand still;
  std::vector<double> means;
  means.push_back(target_mean(env.reset(1)));
  for (int i = 0; i < 9; ++i) means.push_back(target_mean(env.step(still)));  // t = 0.1 .. 0.9 s
  const double dark_level = target_mean(dark.reset(1));
  const double full_level = target_mean(sunlit.reset(1));
  ASSERT_GT(full_level, dark_level + 40);
  const double ambient_level = target_mean(ambient_only.reset(1));
  EXPECT_GT(ambient_level, 0) << "starlight";
  EXPECT_GT(dark_level, ambient_level + 2) << "the Earth's light adds to it";
  EXPECT_NEAR(means[0], full_level, 0.5);
  EXPECT_NEAR(means[1], full_level, 0.5);  // t = 0.1: before the penumbra
  for (int i : {4, 5, 6}) EXPECT_NEAR(means[i], dark_level, 0.5) << "t = " << i * 0.1;
  // Penumbra: factor 0.25 at t = 0.3 and t = 0.7, 0.75 at t = 0.2 and t = 0.8.
  for (const auto& [i, factor] : {std::pair{2, 0.75}, std::pair{3, 0.25}, std::pair{7, 0.25}, std::pair{8, 0.75}})
    EXPECT_NEAR((means[i] - dark_level) / (full_level - dark_level), factor, 0.03) << "t = " << i * 0.1;
  EXPECT_NEAR(means[9], full_level, 0.5);
}

SceneSpec randomised_scene() {
  SceneSpec scene = testing::random_box_scene();
  scene.episode.max_steps = 4;
  scene.randomisation.lighting.emplace();
  scene.randomisation.lighting->irradiance_min = 0.5;
  scene.randomisation.lighting->irradiance_max = 1.5;
  scene.randomisation.lighting->earth_visible_probability = 0.5;
  return scene;
}

TEST(EpisodeLighting, RandomisationDrawsOnItsOwnStream) {
  const SceneSpec plain = testing::random_box_scene();
  const SceneSpec randomised = randomised_scene();
  std::vector<Eigen::Vector3d> suns;
  for (std::uint64_t seed : {3u, 4u, 5u, 6u}) {
    Environment a(plain), b(randomised);
    const StepResult& ra = a.reset(seed);
    const StepResult& rb = b.reset(seed);
    // The initial state and the episode's generator are those of the same seed without it.
    EXPECT_EQ(ra.info.p_C_T_m, rb.info.p_C_T_m);
    EXPECT_EQ(a.step(ChaserCommand{}).info.noise_factor, b.step(ChaserCommand{}).info.noise_factor);
    suns.push_back(b.state().lighting.sun_direction_I);
    // The same seed draws the same sky.
    Environment again(randomised);
    again.reset(seed);
    EXPECT_EQ(again.state().lighting.sun_direction_I, suns.back());
    EXPECT_EQ(again.state().lighting.irradiance, b.state().lighting.irradiance);
  }
  EXPECT_NE(suns[0], suns[1]);
  EXPECT_NE(suns[1], suns[2]);
}

}  // namespace
}  // namespace avt
