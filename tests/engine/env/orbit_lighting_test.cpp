// `lighting.from_orbit` through the environment: the box target held on the V-bar of a 500 km
// equatorial orbit with the sun in the orbit plane goes dark as the reference point enters the
// Earth's conical shadow and comes back as it leaves, its brightness following the visible
// share of the sun's disc (engine/orbit/earth_shadow.h); at t = 0 the orbit's sun lights the
// target exactly as the same sun fixed in I does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

#include "engine/env/environment.h"
#include "engine/env/step.h"
#include "engine/env/step_scratch.h"
#include "engine/image/cv_image.h"
#include "engine/orbit/earth.h"
#include "engine/orbit/earth_shadow.h"
#include "engine/orbit/orbit_sky.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
const double kEarthDiscRad = std::asin(kEarthRadius_m / (kEarthRadius_m + 500e3));

SceneSpec orbit_lit_box(double u0_deg, EclipseModel shadow) {
  SceneSpec scene = testing::box_scene({0, 0, 5}, {10, 20, 0});
  scene.episode.control_period_s = 0.5;
  scene.episode.substeps = 5;
  scene.orbit.model = OrbitModel::Hcw;
  scene.orbit.altitude_km = 500;
  scene.orbit.inclination_deg = 0;
  scene.orbit.argument_of_latitude_deg = u0_deg;
  scene.orbit.sun_direction_E = {-1, 0, 0};  // the sun at +x of E, in the orbit plane
  scene.lighting.emplace();
  scene.lighting->irradiance = 0.6;  // no channel clips
  scene.lighting->ambient = 0.05;
  scene.lighting->from_orbit = true;
  scene.lighting->eclipse.model = shadow;
  return scene;
}

double target_mean(const StepResult& r) { return cv::mean(cv_view(r.observation.rgb), cv_view(r.info.mask) == 1)[0]; }

// The reference point's sun factor at t of the scene's circular orbit.
double sun_factor_at(const SceneSpec& scene, double t) {
  return orbit_sky(orbit_sky_model(scene.orbit, EclipseModel::Conical), OrbitalState{}, t).sun_factor;
}

// Steps `steps` control periods and returns the target's mean grey level at each frame.
std::vector<double> brightness(const SceneSpec& scene, int steps) {
  Environment env(scene);
  std::vector<double> means{target_mean(env.reset(1))};
  for (int i = 0; i < steps; ++i) means.push_back(target_mean(env.step(ChaserCommand{})));
  return means;
}

// The target's brightness through a pass of the penumbra that starts 2 s into the episode:
// above starlight it is the share of the sun's disc left, and the umbra leaves starlight alone.
void expect_brightness_follows_the_sun(SceneSpec scene, bool entering) {
  const double n = reference_mean_motion(scene.orbit);
  const double lead_s = 2;
  const double edge_deg = entering ? 180 - kEarthDiscRad * kDegPerRad : 180 + kEarthDiscRad * kDegPerRad;
  scene.orbit.argument_of_latitude_deg = edge_deg - 0.2666 - n * lead_s * kDegPerRad;
  const int steps = static_cast<int>((lead_s + 2 * 0.2666 / (n * kDegPerRad) + 2) / 0.5);  // 12.4 s
  SceneSpec umbra = scene;
  umbra.orbit.argument_of_latitude_deg = 180;
  const double dark = brightness(umbra, 0)[0];
  const std::vector<double> means = brightness(scene, steps);
  const double full = entering ? means.front() : means.back();
  ASSERT_GT(full, dark + 40) << "the sunlit box is bright";
  EXPECT_NEAR(entering ? means.back() : means.front(), dark, 0.5) << "umbra: starlight alone";
  int partial = 0;
  for (std::size_t i = 0; i < means.size(); ++i) {
    const double factor = sun_factor_at(scene, 0.5 * i);
    if (factor > 0.05 && factor < 0.95) ++partial;
    EXPECT_NEAR((means[i] - dark) / (full - dark), factor, 0.03) << "t = " << 0.5 * i;
  }
  EXPECT_GE(partial, 12) << "the 8.4 s penumbra spans some 16 frames";
}

TEST(OrbitLighting, TargetGoesDarkInTheEarthsShadow) {
  // Entering, the sun sets behind the chaser: the V-bar target ahead is front-lit.
  expect_brightness_follows_the_sun(orbit_lit_box(0, EclipseModel::Conical), true);
}

TEST(OrbitLighting, TargetComesBackAsTheOrbitLeavesTheShadow) {
  // Leaving, the sun rises ahead (a V-bar target is back-lit): look up the R-bar instead, where
  // the rising sun, 22 deg below the local horizontal, lights the camera's side at 68 deg.
  SceneSpec scene = orbit_lit_box(0, EclipseModel::Conical);
  scene.orbit.boresight = Boresight::RBar;
  scene.lighting->irradiance = 1.5;  // a grazing sun: the same grey levels without clipping
  expect_brightness_follows_the_sun(scene, false);
}

TEST(OrbitLighting, CylindricalShadowSwitchesTheSunAtOnce) {
  // The cylinder's edge sits at the middle of the cone's penumbra.
  const double n = reference_mean_motion(orbit_lit_box(0, EclipseModel::Cylindrical).orbit);
  const double u0_deg = 180 - kEarthDiscRad * kDegPerRad - n * 1.25 * kDegPerRad;  // the edge at t = 1.25 s
  const std::vector<double> means = brightness(orbit_lit_box(u0_deg, EclipseModel::Cylindrical), 4);
  const double dark = brightness(orbit_lit_box(180, EclipseModel::Cylindrical), 0)[0];
  EXPECT_GT(means[2], dark + 40);  // t = 1.0 s: sunlit
  for (int i : {3, 4}) EXPECT_NEAR(means[i], dark, 0.5) << "t = " << 0.5 * i;
}

TEST(OrbitLighting, OrbitSunLightsAsTheSameSunFixedInI) {
  // At t = 0 the orbit's sun (u0 = 30 deg) is a fixed sun_direction_I: the same target within a
  // grey level (the directions agree to rounding; the Earth's texture behind it has turned).
  SceneSpec orbit_scene = orbit_lit_box(30, EclipseModel::Schedule);
  orbit_scene.lighting->earth.visible = true;  // the albedo light from nadir too
  SceneSpec fixed = orbit_scene;
  fixed.orbit = OrbitSpec{};
  fixed.lighting->from_orbit = false;
  fixed.lighting->sun_direction_I = orbit_sky(orbit_sky_model(orbit_scene.orbit, EclipseModel::Schedule),
                                              OrbitalState{}, 0).sun_direction_I;
  fixed.lighting->earth.nadir_I = {0, 1, 0};  // the V-bar's nadir
  Environment a(orbit_scene), b(fixed);
  const StepResult& ra = a.reset(1);
  const StepResult& rb = b.reset(1);
  cv::Mat diff;
  cv::absdiff(cv_view(ra.observation.rgb), cv_view(rb.observation.rgb), diff);
  const cv::Mat on_target = cv_view(ra.info.mask) == 1;
  ASSERT_GT(cv::countNonZero(on_target), 1000);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  double max_diff = 0;
  for (const cv::Mat& channel : channels) {
    double channel_max = 0;
    cv::minMaxLoc(channel, nullptr, &channel_max, nullptr, nullptr, on_target);
    max_diff = std::max(max_diff, channel_max);
  }
  EXPECT_LE(max_diff, 1.0);
  EXPECT_GT(target_mean(ra), 20);
  EXPECT_EQ(a.state().lighting.sun_direction_I, fixed.lighting->sun_direction_I);
}

TEST(OrbitLighting, StepTurnsTheSunAtTheMeanMotionUnderEitherModel) {
  // Physics steps alone (no render), then the frame's lights: the chaser holds its attitude in
  // LVLH, so the camera sees the in-plane sun turn at n, under hcw's circular reference and
  // two_body's integrated one alike; the Earth stays straight down the image.
  for (const OrbitModel model : {OrbitModel::Hcw, OrbitModel::TwoBody}) {
    SceneSpec scene = orbit_lit_box(30, EclipseModel::Conical);
    scene.orbit.model = model;
    const auto world = CompiledWorld::compile(scene);
    auto scratch = std::make_unique<StepScratch>(*world);
    EpisodeState state;
    reset_physics(*world, state, *scratch, 1);
    std::vector<DrawItem> items;
    Lighting start, later;
    camera_view(*world, state, *scratch, items, start);
    for (int i = 0; i < 200; ++i) step_physics(*world, state, *scratch, ChaserCommand{});  // 100 s
    camera_view(*world, state, *scratch, items, later);
    const double n = reference_mean_motion(scene.orbit);
    const double turned = std::atan2(start.sun_direction_C.cross(later.sun_direction_C).norm(),
                                     start.sun_direction_C.dot(later.sun_direction_C));
    EXPECT_NEAR(turned, n * state.time_s, 1e-6) << to_string(model);
    EXPECT_NEAR(state.time_s, 100, 1e-9);
    EXPECT_LT((later.earth.nadir_C - Eigen::Vector3d::UnitY()).norm(), 1e-9) << to_string(model);
    EXPECT_NEAR(later.earth.altitude_m, 500e3, 1.0) << to_string(model);
    EXPECT_EQ(later.sun_scale, 0.6) << "u = 36 deg: full sun";
  }
}

TEST(OrbitLighting, ExampleScenePassesThroughTheShadowWhereItsDocsSay) {
  // scenes/examples/orbit_eclipse.json (docs/orbit.md): penumbra 30.0-38.4 s, umbra to 2175.6 s,
  // full sun again from 2184.0 s, inside its 2220 s.
  const SceneSpec scene = load_scene(std::string(AVT_SOURCE_DIR) + "/scenes/examples/orbit_eclipse.json");
  ASSERT_TRUE(scene.lighting && scene.lighting->from_orbit);
  const OrbitSkyModel model = orbit_sky_model(scene.orbit, scene.lighting->eclipse.model);
  const auto factor = [&](double t) { return orbit_sky(model, OrbitalState{}, t).sun_factor; };
  EXPECT_EQ(factor(0), 1.0);
  EXPECT_EQ(factor(29.9), 1.0);
  EXPECT_LT(factor(30.2), 1.0);
  EXPECT_GT(factor(38.2), 0.0);
  EXPECT_EQ(factor(38.6), 0.0);
  EXPECT_EQ(factor(2175.4), 0.0);
  EXPECT_GT(factor(2175.8), 0.0);
  EXPECT_LT(factor(2183.8), 1.0);
  EXPECT_EQ(factor(2184.2), 1.0);
  EXPECT_GT(scene.episode.max_steps * scene.episode.control_period_s, 2184.2 + 20);
}

}  // namespace
}  // namespace avt
