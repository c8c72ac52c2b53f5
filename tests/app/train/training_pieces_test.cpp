// The pieces `avt train` is built from, on known inputs: the reward variants of paper Table 6,
// the target splits, and the CSV that a resumed training continues.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "app/common/library_scene.h"
#include "app/train/privileged_state.h"
#include "app/train/resumable_csv.h"
#include "app/train/reward_variant.h"
#include "app/train/training_conditions.h"
#include "engine/env/compiled_world.h"
#include "engine/scene/scene_json.h"
#include "app/train/training_scene.h"
#include "engine/env/reward.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

// Reward of one step in view and out of view, at e = 2 m, under a variant.
std::pair<double, double> rewards(const std::string& variant) {
  EpisodeSpec e;
  apply_reward_variant(variant, e);
  return {step_reward(e, true, 2.0), step_reward(e, false, 2.0)};
}

TEST(RewardVariant, TheThreeRewardsOfTable6) {
  EXPECT_EQ(rewards("original"), std::make_pair(1.0 - 2.0, -5.0 - 2.0));  // Eq. 13-15
  EXPECT_EQ(rewards("no-visible"), std::make_pair(-2.0, -2.0));          // Eq. 18
  EXPECT_EQ(rewards("pm1"), std::make_pair(1.0 - 2.0, -1.0 - 2.0));       // Eq. 20
}

TEST(RewardVariant, AnUnknownNameIsAnInputErrorNamingTheFlag) {
  EpisodeSpec e;
  try {
    apply_reward_variant("shaped", e);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "--reward");
    EXPECT_NE(std::string(error.what()).find("shaped"), std::string::npos);
  }
}

TEST(TrainingScene, TrainAndEvalSplitsAreTheTwelveAndSixAndDisjoint) {
  const std::vector<std::string> train = target_models("train"), held_out = target_models("eval");
  EXPECT_EQ(train.size(), 12u);
  EXPECT_EQ(held_out.size(), 6u);
  std::set<std::string> all(train.begin(), train.end());
  all.insert(held_out.begin(), held_out.end());
  EXPECT_EQ(all.size(), 18u);
  EXPECT_EQ(target_models("single:capsule_03"), std::vector<std::string>{"capsule_03"});
  EXPECT_THROW(target_models("single:no_such_model"), InputError);
}

TEST(TrainingScene, SceneWithModelKeepsTheBaseAndSwapsTheTarget) {
  SceneSpec base;
  base.chaser.actuator = ActuatorMode::Velocity;
  TargetSpec t;
  t.model = "asteroid_05";
  t.mass_kg = 800;
  base.targets = {t, t};
  const SceneSpec s = scene_with_model(base, "capsule_03");
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].model, "capsule_03");
  EXPECT_EQ(s.chaser.actuator, ActuatorMode::Velocity);
}

TEST(TrainingConditions, EachEpisodeDrawsTable3sPerturbationsAndASkyFromItsSeedAlone) {
  const SceneSpec base = scene_with_model(load_scene(std::string(AVT_SOURCE_DIR) + "/scenes/experiments/base.json"),
                                          "satellite_01");
  EXPECT_EQ(scene_to_json(episode_conditions(base, ConditionDraw::None, 7)), scene_to_json(base));
  std::set<int> blur_levels;
  int noisy = 0, delayed = 0, lit = 0, sensed = 0, eclipses = 0;
  const int episodes = 400;
  for (int seed = 0; seed < episodes; ++seed) {
    const SceneSpec e = episode_conditions(base, ConditionDraw::All, seed);
    // The same seed, the same conditions; and nothing but the conditions changes.
    ASSERT_EQ(scene_to_json(e), scene_to_json(episode_conditions(base, ConditionDraw::All, seed)));
    ASSERT_TRUE(differs_only_in_conditions(base, e));
    blur_levels.insert(e.perturbations.blur_level);
    noisy += e.perturbations.actuator_noise;
    delayed += e.perturbations.time_delay;
    lit += e.lighting.has_value();
    sensed += e.sensors.camera.enabled;
    eclipses += e.lighting && e.lighting->eclipse.end_s > e.lighting->eclipse.start_s;
    // Perturbations alone leave the sky as it is, and the sky alone the perturbations.
    const SceneSpec p = episode_conditions(base, ConditionDraw::Perturbations, seed);
    ASSERT_FALSE(p.lighting.has_value());
    ASSERT_EQ(episode_conditions(base, ConditionDraw::Sky, seed).perturbations.blur_level, 0);
  }
  EXPECT_EQ(blur_levels, (std::set<int>{0, 1, 2, 3, 4}));
  // Binomial shares, four standard deviations wide.
  const auto near = [&](int count, double p) { return std::abs(count - p * episodes) < 4 * std::sqrt(episodes * p * (1 - p)); };
  EXPECT_TRUE(near(noisy, 0.5)) << noisy;
  EXPECT_TRUE(near(delayed, 0.5)) << delayed;
  EXPECT_TRUE(near(lit, 0.6)) << lit;
  EXPECT_TRUE(near(sensed, 0.5)) << sensed;
  EXPECT_TRUE(near(eclipses, 0.6 * 0.2)) << eclipses;
  EXPECT_THROW(parse_condition_draw("storms"), InputError);
}

TEST(ResumableCsv, KeepsTheEpisodesBelowTheResumePointAndDropsATornLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("avt_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    // What a killed run leaves: a .part.csv with a last line cut mid-write.
    std::ofstream part(dir / "log.part.csv");
    part << "episode,return\n0,1.5\n1,2.5\n2,3.5\nx";
  }
  ResumableCsv csv(dir / "log.csv", {"episode", "return"}, 2);
  ASSERT_EQ(csv.rows().size(), 2u);
  EXPECT_EQ(csv.rows()[1], (std::vector<std::string>{"1", "2.5"}));
  csv.write_row({"2", "9"});
  csv.close();
  std::ifstream in(dir / "log.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "episode,return\n0,1.5\n1,2.5\n2,9\n");
  std::filesystem::remove_all(dir);
}

TEST(PrivilegedState, HoldsTheErrorAndBothVelocitiesInCameraAxesAndTheLostClock) {
  // The chaser yawed by +90 deg about z: a velocity along x of I is along -y of C (= B).
  StepInfo info;
  info.p_C_T_m = Eigen::Vector3d(1, 2, 5);
  info.chaser.q_I_body = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  info.chaser.v_I_mps = Eigen::Vector3d(0, 2, 0);
  BodyState target;
  target.v_I_mps = Eigen::Vector3d(1, 0, 0);
  info.targets.push_back(target);
  info.in_view = true;
  info.lost_steps = 5;
  EpisodeSpec episode;  // r* = (0, 0, 5), W = 20
  const PrivilegedState s = privileged_state(info, episode);
  const float expected[kPrivilegedStateSize] = {1, 2, 0, 0, -1, 0, 2, 0, 0, 1, 0.25f};
  for (int i = 0; i < kPrivilegedStateSize; ++i) EXPECT_NEAR(s[i], expected[i], 1e-6) << i;
}

}  // namespace
}  // namespace avt
