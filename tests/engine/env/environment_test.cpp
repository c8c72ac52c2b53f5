#include "engine/env/environment.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/env/action_set.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

// A seeded random action sequence, the same for every environment it drives.
std::vector<ChaserCommand> random_commands(const ChaserSpec& chaser, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<ChaserCommand> commands;
  for (int i = 0; i < count; ++i) commands.push_back(command_from_action(rng() % kActionCount, chaser));
  return commands;
}

std::vector<double> trajectory(Environment& env, std::uint64_t seed, const std::vector<ChaserCommand>& commands) {
  std::vector<double> values;
  const auto record = [&](const StepResult& r) {
    for (double v : {r.info.p_C_T_m.x(), r.info.p_C_T_m.y(), r.info.p_C_T_m.z(), r.info.q_C_T.w(), r.info.q_C_T.x(),
                     r.info.chaser.p_I_m.x(), r.info.chaser.v_I_mps.z(), r.reward, r.observation.time_s})
      values.push_back(v);
    values.push_back(cv::sum(cv_view(r.observation.rgb))[0]);
  };
  record(env.reset(seed));
  for (const ChaserCommand& c : commands) record(env.step(c));
  return values;
}

TEST(Environment, SameSeedGivesIdenticalTrajectory) {
  SceneSpec scene = testing::random_box_scene();
  scene.perturbations.actuator_noise = true;
  scene.perturbations.time_delay = true;
  scene.targets[0].tumble = true;
  const auto commands = random_commands(scene.chaser, 60, 1);
  Environment a(scene), b(scene);
  const auto first = trajectory(a, 42, commands);
  EXPECT_EQ(first, trajectory(b, 42, commands));
  EXPECT_EQ(first, trajectory(a, 42, commands));  // a reset leaves nothing behind
  EXPECT_NE(first, trajectory(a, 43, commands));
}

TEST(Environment, InitialStatesFollowThePaperDistribution) {
  Environment env(testing::random_box_scene());
  const int n = 400;
  double sum_x = 0, sum_v = 0, sum_v_sq = 0;
  for (int seed = 0; seed < n; ++seed) {
    const StepResult& r = env.reset(seed);
    ASSERT_TRUE(r.info.in_view) << seed;
    ASSERT_GE(r.info.p_C_T_m.z(), 2.0);
    ASSERT_LE(r.info.p_C_T_m.z(), 12.0);
    ASSERT_EQ(r.info.chaser.p_I_m, Eigen::Vector3d::Zero());
    sum_x += r.info.p_C_T_m.x();
    const Eigen::Vector3d v = r.info.targets[0].v_I_mps;
    sum_v += v.sum();
    sum_v_sq += v.squaredNorm();
  }
  EXPECT_NEAR(sum_x / n, 0.0, 0.15);
  const double mean_v = sum_v / (3 * n);
  EXPECT_NEAR(mean_v, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum_v_sq / (3 * n) - mean_v * mean_v), 0.3, 0.03);
}

TEST(Environment, ForceIsSaturatedAtFiftyNewtons) {
  Environment env(testing::box_scene({0, 0, 15}));
  env.reset(0);
  ChaserCommand push;
  push.u_B = {500, -500, 20};
  const StepResult& r = env.step(push);
  const Eigen::Vector3d expected_v = Eigen::Vector3d(50, -50, 20) / 113.9 * 0.1;
  EXPECT_NEAR((r.info.chaser.v_I_mps - expected_v).norm(), 0, 1e-5);
}

TEST(Environment, VelocityModeHoldsTheSaturatedVelocity) {
  SceneSpec scene = testing::box_scene({0, 0, 15});
  scene.chaser.actuator = ActuatorMode::Velocity;
  Environment env(scene);
  env.reset(0);
  ChaserCommand c;
  c.u_B = {9, 0, -1};
  for (int i = 0; i < 10; ++i) env.step(c);
  const StepResult& r = env.last();
  EXPECT_NEAR((r.info.chaser.v_I_mps - Eigen::Vector3d(5, 0, -1)).norm(), 0, 1e-5);
  EXPECT_NEAR(r.info.chaser.p_I_m.x(), 5.0, 1e-3);
}

TEST(Environment, PositionModeMovesHalfAMetrePerActionAndStops) {
  SceneSpec scene = testing::box_scene({0, 0, 15});
  scene.chaser.actuator = ActuatorMode::Position;
  Environment env(scene);
  env.reset(0);
  for (int i = 0; i < 4; ++i) env.step(command_from_action(7, scene.chaser));  // (+1, +1, 0)
  const StepResult& r = env.last();
  EXPECT_NEAR((r.info.chaser.p_I_m - Eigen::Vector3d(2.0, 2.0, 0)).norm(), 0, 1e-3);
  EXPECT_NEAR(r.info.chaser.v_I_mps.norm(), 0, 1e-6);
}

TEST(Environment, DelayLengthensThePeriod) {
  SceneSpec scene = testing::box_scene();
  scene.perturbations.time_delay = true;
  Environment env(scene);
  env.reset(1);
  double expected_time = 0;
  for (int i = 0; i < 50; ++i) {
    const StepResult& r = env.step(command_from_action(0, scene.chaser));
    ASSERT_GE(r.info.delay_s, 0.0);
    ASSERT_LE(r.info.delay_s, 0.5);
    expected_time += 0.1 + r.info.delay_s;
    ASSERT_NEAR(r.observation.time_s, expected_time, 1e-9);
  }
}

TEST(Environment, RewardAndDelayedEndingOnADepartingTarget) {
  // The target leaves the view sideways at 2 m/s; the idle chaser cannot follow.
  SceneSpec scene = testing::box_scene();
  scene.targets[0].initial.v_C_T_mps = {2.0, 0, 0};
  Environment env(scene);
  env.reset(0);
  int first_lost = -1, lost_run = 0;
  for (int step = 1; step <= 200; ++step) {
    const StepResult& r = env.step(command_from_action(0, scene.chaser));
    const double expected_x = 2.0 * 0.1 * step;
    ASSERT_NEAR(r.info.p_C_T_m.x(), expected_x, 1e-4);
    const bool in_view = std::abs(expected_x / 5.0) <= std::tan(M_PI / 6);
    ASSERT_EQ(r.info.in_view, in_view) << step;
    ASSERT_NEAR(r.info.error_m, expected_x, 1e-4);
    ASSERT_NEAR(r.reward, (in_view ? 1.0 : -5.0) - expected_x, 1e-4);
    lost_run = in_view ? 0 : lost_run + 1;
    if (!in_view && first_lost < 0) first_lost = step;
    // Terminated exactly when the lost count first exceeds W = 20.
    ASSERT_EQ(r.terminated, lost_run > 20) << step;
    if (r.terminated) {
      EXPECT_EQ(step, first_lost + 20);
      return;
    }
  }
  FAIL() << "never terminated";
}

TEST(Environment, TruncatesAtMaxSteps) {
  SceneSpec scene = testing::box_scene();
  scene.episode.max_steps = 12;
  Environment env(scene);
  env.reset(0);
  for (int i = 1; i <= 12; ++i) {
    const StepResult& r = env.step(command_from_action(0, scene.chaser));
    EXPECT_EQ(r.truncated, i == 12);
    EXPECT_FALSE(r.terminated);
  }
}

TEST(Environment, BlurredObservationIsTheAverageOfTheLastFrames) {
  SceneSpec sharp_scene = testing::box_scene({0, 0, 5}, {0, 0, 0}, {0, 40, 20});
  sharp_scene.targets[0].initial.v_C_T_mps = {0.5, 0.2, 0};
  SceneSpec blurred_scene = sharp_scene;
  blurred_scene.perturbations.blur_level = 3;  // N = 4
  Environment sharp(sharp_scene), blurred(blurred_scene);
  std::vector<cv::Mat> frames{cv_view(sharp.reset(0).observation.rgb).clone()};
  blurred.reset(0);
  const ChaserCommand idle = command_from_action(0, sharp_scene.chaser);
  for (int step = 1; step <= 10; ++step) {
    frames.push_back(cv_view(sharp.step(idle).observation.rgb).clone());
    const cv::Mat observed = cv_view(blurred.step(idle).observation.rgb);
    cv::Mat sum = cv::Mat::zeros(observed.size(), CV_32FC3);
    for (int k = 0; k < 4; ++k) {
      const cv::Mat& f = frames[std::max(0, static_cast<int>(frames.size()) - 1 - k)];
      cv::add(sum, f, sum, cv::noArray(), CV_32FC3);
    }
    cv::Mat expected;
    sum.convertTo(expected, CV_8UC3, 0.25);
    double max_difference = cv::norm(observed, expected, cv::NORM_INF);
    ASSERT_LE(max_difference, 1.0) << "step " << step;
  }
  // And the blur really blurs: the observation differs from the newest frame.
  EXPECT_GT(cv::norm(cv_view(blurred.last().observation.rgb), frames.back(), cv::NORM_L1), 1000);
}

}  // namespace
}  // namespace avt
