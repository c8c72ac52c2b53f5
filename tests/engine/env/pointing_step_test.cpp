// chaser.attitude through the real engine step, physics only (no render per step): the
// pointing law brings a static off-axis target onto the optical axis in the time the
// attitude loop predicts; a fixed chaser (the default) ignores turns bit for bit; snapshots
// and thread counts change nothing; bad values are InputErrors naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/core/utility.hpp>

#include "engine/env/action_set.h"
#include "engine/env/pointing_law.h"
#include "engine/env/step.h"
#include "engine/env/vector_env.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/physics_run.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using testing::PhysicsRun;

// The tracked target in C now (what the ground truth's p_C_T says).
Eigen::Vector3d p_C_T_m(const PhysicsRun& run) {
  return camera_pose_I(*run.world, run.chaser()).inverse() * run.target().p_I_m;
}

// One step whose command is the pointing law on the true line of sight.
void point(PhysicsRun& run) {
  ChaserCommand command;
  command.turn_C_rad = turn_towards_C(p_C_T_m(run));
  step_physics(*run.world, run.state, *run.scratch, command);
}

SceneSpec controlled_scene(Eigen::Vector3d p_C_T) {
  SceneSpec scene = testing::box_scene(p_C_T);
  scene.chaser.attitude = AttitudeMode::Controlled;
  return scene;
}

TEST(PointingStep, LawCentresAStaticOffAxisTargetInThePredictedTime) {
  // 1 m right and 0.5 m down at 5 m: 12.6 deg off the axis, inside the loop's linear band
  // (2 zeta w_max / w_n = 15 deg), so the error follows the critically damped PD
  // phi0 (1 + w_n t) exp(-w_n t) once the torque leaves its bound.
  PhysicsRun run(controlled_scene({1.0, 0.5, 5.0}));
  const ChaserSpec& chaser = run.world->scene().chaser;
  const double phi0 = pointing_error_deg(p_C_T_m(run)) * kDeg, w_n = chaser.attitude_bandwidth_radps;
  const double tol = 0.5 * kDeg;
  double linear_s = 0;  // the unsaturated response's time to 0.5 deg
  while (phi0 * (1 + w_n * linear_s) * std::exp(-w_n * linear_s) > tol) linear_s += 1e-3;
  // At the start the PD asks 2 zeta w_n J w_cmd > tau_max: the wheel's bound delays it by at
  // most the time it takes to reach that rate at tau_max / J.
  const double J = AttitudeLimits::from_chaser(chaser).inertia_kgm2.maxCoeff();
  const double w_cmd0 = std::min(w_n / 2 * phi0, chaser.max_body_rate_degps * kDeg);
  const double saturation_s = w_cmd0 * J / chaser.max_wheel_torque_nm;
  const double period = run.world->constants().control_period_s;
  double settled_s = -1;
  for (int k = 1; k <= 300; ++k) {
    point(run);
    const double error_deg = pointing_error_deg(p_C_T_m(run));
    if (error_deg >= 0.5) settled_s = -1;
    else if (settled_s < 0) settled_s = k * period;
    EXPECT_LE(run.scratch->physics.chaser_state().w_I_radps.norm(), chaser.max_body_rate_degps * kDeg * (1 + 1e-5));
  }
  ASSERT_GT(settled_s, 0) << "the target never stayed within 0.5 deg";
  EXPECT_LE(settled_s, linear_s + saturation_s + period) << "linear " << linear_s << " s";
  // And no faster than the wheels allow: the body must turn (nearly) onto the line of sight
  // from its centre, at best bang-bang, 2 sqrt(theta J / tau_max).
  const Eigen::Vector3d p_B_T = Eigen::Vector3d(1.0, 0.5, 5.0) + run.world->p_B_C();  // at reset
  const double theta = pointing_error_deg(p_B_T) * kDeg - tol;
  EXPECT_GE(settled_s, 2 * std::sqrt(theta * J / chaser.max_wheel_torque_nm));
  EXPECT_LT(pointing_error_deg(p_C_T_m(run)), 0.05);  // and it keeps converging
  // Turning moved no translation: the chaser's centre stays where it was.
  EXPECT_LT(run.scratch->physics.chaser_state().p_I_m.norm(), 1e-6);
}

TEST(PointingStep, FixedChaserIgnoresTurnsBitForBit) {
  // The default scene (no attitude field): turn commands change no bit of the episode.
  const SceneSpec scene = testing::perturbed_box_scene();
  ASSERT_EQ(scene.chaser.attitude, AttitudeMode::Fixed);
  PhysicsRun plain(scene), turned(scene);
  for (int k = 0; k < 40; ++k) {
    ChaserCommand command = command_from_action(k % 11, scene.chaser);
    step_physics(*plain.world, plain.state, *plain.scratch, command);
    command.turn_C_rad = {0.3, -0.2, 0.1};
    step_physics(*turned.world, turned.state, *turned.scratch, command);
  }
  EXPECT_EQ(plain.state.physics.chaser.R_I_P, turned.state.physics.chaser.R_I_P);
  EXPECT_EQ(plain.state.physics.chaser.p_I_m, turned.state.physics.chaser.p_I_m);
  EXPECT_EQ(plain.state.physics.targets[0].p_I_m, turned.state.physics.targets[0].p_I_m);
  EXPECT_EQ(plain.state.physics.targets[0].R_I_P, turned.state.physics.targets[0].R_I_P);
  EXPECT_EQ(plain.state.physics.chaser.R_I_P, Eigen::Matrix3d::Identity());
  EXPECT_EQ(plain.state.physics.chaser.w_I_radps, Eigen::Vector3d::Zero());
}

TEST(PointingStep, SnapshotOfATurningChaserContinuesBitForBit) {
  SceneSpec scene = controlled_scene({1.5, -0.8, 6.0});
  scene.targets[0].initial.v_C_T_mps = {0.1, 0.05, 0};
  PhysicsRun run(scene);
  for (int k = 0; k < 15; ++k) point(run);
  ASSERT_GT(run.state.physics.chaser.w_I_radps.norm(), 1e-3);  // mid-turn
  EpisodeState copy = run.state;
  ChaserCommand command;
  command.u_B = {2, -1, 0.5};
  command.turn_C_rad = {0.05, 0.02, -0.01};
  for (int k = 0; k < 20; ++k) step_physics(*run.world, run.state, *run.scratch, command);
  StepScratch other(*run.world);
  for (int k = 0; k < 20; ++k) step_physics(*run.world, copy, other, command);
  EXPECT_EQ(copy.physics.chaser.R_I_P, run.state.physics.chaser.R_I_P);
  EXPECT_EQ(copy.physics.chaser.w_I_radps, run.state.physics.chaser.w_I_radps);
  EXPECT_EQ(copy.physics.chaser.p_I_m, run.state.physics.chaser.p_I_m);
}

TEST(PointingStep, SameSeedSameTurnsWhateverTheThreadCount) {
  SceneSpec scene = testing::random_box_scene();
  scene.chaser.attitude = AttitudeMode::Controlled;
  scene.chaser.action_space = ActionSpace::Continuous;
  scene.episode.max_steps = 7;  // autoresets within the run
  const int threads_before = cv::getNumThreads();
  const auto run = [&](int threads) {
    cv::setNumThreads(threads);
    VectorEnv vec(scene, 3);
    vec.reset(11);
    std::vector<double> bits;
    for (int step = 0; step < 12; ++step) {
      const double a[6] = {0.2, -0.1, 0.05, 0.8 * std::sin(step), -0.5, 0.3};
      vec.step(std::vector<ChaserCommand>(3, command_from_continuous_action(a, scene.chaser)));
      for (int i = 0; i < vec.size(); ++i) {
        const ExactBodyState& c = vec.state(i).physics.chaser;
        bits.insert(bits.end(), c.R_I_P.data(), c.R_I_P.data() + 9);
        bits.insert(bits.end(), c.w_I_radps.data(), c.w_I_radps.data() + 3);
      }
    }
    return bits;
  };
  const std::vector<double> one = run(1), two = run(2);
  cv::setNumThreads(threads_before);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, run(1));
}

TEST(PointingStep, ContinuousTurnOfOneAsksForTheRateBound) {
  ChaserSpec chaser;
  chaser.action_space = ActionSpace::Continuous;
  EXPECT_EQ(continuous_action_size(chaser), 3);
  chaser.attitude = AttitudeMode::Controlled;
  EXPECT_EQ(continuous_action_size(chaser), 6);
  const double a[6] = {0, 0, 0, 1, -0.5, 3};
  const ChaserCommand c = command_from_continuous_action(a, chaser);
  // One unit is the linear band's edge 2 zeta w_max / w_n (15 deg with the defaults): the
  // loop then asks for the full rate bound.
  const double unit = 2 * chaser.attitude_damping * chaser.max_body_rate_degps * kDeg / chaser.attitude_bandwidth_radps;
  EXPECT_NEAR(unit, 15 * kDeg, 1e-12);
  EXPECT_LT((c.turn_C_rad - Eigen::Vector3d(unit, -0.5 * unit, unit)).norm(), 1e-15);  // clipped to [-1, 1]
}

// The message of scene_from_json for the box scene with chaser.key = value, or "".
std::string chaser_error(const char* key, const nlohmann::json& value) {
  nlohmann::json doc = scene_to_json(testing::box_scene());
  doc["chaser"][key] = value;
  try {
    scene_from_json(doc, "inline.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PointingStep, BadAttitudeFieldsAreInputErrorsNamingTheField) {
  EXPECT_NE(chaser_error("max_wheel_torque_nm", -1.0).find("max_wheel_torque_nm"), std::string::npos);
  EXPECT_NE(chaser_error("max_body_rate_degps", 0.0).find("max_body_rate_degps"), std::string::npos);
  const std::string mode = chaser_error("attitude", "spinning");
  EXPECT_NE(mode.find("attitude"), std::string::npos);
  EXPECT_NE(mode.find("controlled"), std::string::npos);  // it lists the accepted names
  EXPECT_NE(chaser_error("inertia_kgm2", nlohmann::json::array({10, 0, 10})).find("inertia_kgm2"), std::string::npos);
  EXPECT_EQ(chaser_error("attitude", "controlled"), "");
}

}  // namespace
}  // namespace avt
