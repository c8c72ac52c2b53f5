// An episode's conditions changed between episodes (Environment::change_conditions, as
// training draws them): the next reset gives the bits of a fresh environment of that scene,
// for perturbations and sky alike, and a change of anything else is refused.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <stdexcept>

#include "engine/env/environment.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

bool same_pixels(const Image8u3& a, const Image8u3& b) { return cv::norm(cv_view(a), cv_view(b), cv::NORM_INF) == 0; }

// The scene under blur 2, actuator noise and delay, lit from the side.
SceneSpec perturbed(const SceneSpec& base) {
  SceneSpec scene = base;
  scene.perturbations.blur_level = 2;
  scene.perturbations.actuator_noise = true;
  scene.perturbations.time_delay = true;
  scene.lighting.emplace();
  scene.lighting->sun_azimuth_deg = 90;
  return scene;
}

// Steps with a constant command: the chaser's positions, the last frame and the time.
struct Trace {
  std::vector<Eigen::Vector3d> p_I_chaser_m;
  Image8u3 last_rgb;
  double time_s = 0;
};
Trace run(Environment& env, std::uint64_t seed) {
  Trace r;
  env.reset(seed);
  ChaserCommand command;
  command.action = 1;
  command.u_B = Eigen::Vector3d(0.3, 0, 0.1);
  for (int i = 0; i < 8; ++i) r.p_I_chaser_m.push_back(env.step(command).info.chaser.p_I_m);
  r.last_rgb = env.last().observation.rgb;
  r.time_s = env.last().observation.time_s;
  return r;
}

TEST(EpisodeConditions, ChangedConditionsGiveTheEpisodeOfAFreshEnvironment) {
  const SceneSpec base = testing::random_box_scene();
  const SceneSpec changed = perturbed(base);
  Environment edited(base), reference(changed);
  const Trace before = run(edited, 5);
  edited.change_conditions(changed);
  const Trace after = run(edited, 5), expected = run(reference, 5);
  EXPECT_EQ(after.p_I_chaser_m, expected.p_I_chaser_m);
  EXPECT_EQ(after.time_s, expected.time_s);
  EXPECT_TRUE(same_pixels(after.last_rgb, expected.last_rgb));
  // The change is real: the delay stretched the steps and the sky relit the frame.
  EXPECT_GT(after.time_s, before.time_s);
  EXPECT_FALSE(same_pixels(after.last_rgb, before.last_rgb));
  // And back: the base scene's episode again.
  edited.change_conditions(base);
  const Trace again = run(edited, 5);
  EXPECT_EQ(again.p_I_chaser_m, before.p_I_chaser_m);
  EXPECT_TRUE(same_pixels(again.last_rgb, before.last_rgb));
}

TEST(EpisodeConditions, AChangeOfTheWorldItselfIsRefused) {
  const SceneSpec base = testing::random_box_scene();
  Environment env(base);
  SceneSpec heavier = base;
  heavier.chaser.mass_kg *= 2;
  EXPECT_THROW(env.change_conditions(heavier), std::invalid_argument);
  EXPECT_TRUE(differs_only_in_conditions(base, perturbed(base)));
  EXPECT_FALSE(differs_only_in_sky(base, perturbed(base)));
}

}  // namespace
}  // namespace avt
