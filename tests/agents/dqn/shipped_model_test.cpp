// The models users get: assets/models/convnet_rgbd.avtdqn loads, declares what it was trained
// for, and tracks a training target it has seen for 300 steps from the paper's start states;
// the DAgger student (student_rgbd.avtdqn) does so under blur 4 and a side-lit sky, where a
// DRLAVT network trained on the paper's sky alone (convnet_rgbd_previous.avtdqn) loses it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "engine/env/environment.h"
#include "engine/io/target_library.h"
#include "engine/scene/scene_json.h"
#include "tests/agents/agent_loop.h"

namespace avt {
namespace {

const std::string kShippedModel = std::string(AVT_SOURCE_DIR) + "/assets/models/convnet_rgbd.avtdqn";
const std::string kStudentModel = std::string(AVT_SOURCE_DIR) + "/assets/models/student_rgbd.avtdqn";

// The experiments' base scene (position actuation, as trained) on one training target.
SceneSpec training_target_scene() {
  SceneSpec scene = load_scene(std::string(AVT_SOURCE_DIR) + "/scenes/experiments/base.json");
  scene.chaser.actuator = ActuatorMode::Position;
  scene.targets.resize(1);
  scene.targets[0].model = TargetLibrary::shipped().split("train").front().name;
  scene.targets[0].mesh_path.clear();
  return scene;
}

TEST(ShippedModel, DeclaresPositionActuationAndTheCameraItWasTrainedWith) {
  const std::unique_ptr<Agent> agent = make_agent("dqn:" + kShippedModel);
  const AgentRequirements r = agent->requirements();
  ASSERT_TRUE(r.actuator);
  EXPECT_EQ(*r.actuator, ActuatorMode::Position);
  SceneSpec force_scene = training_target_scene();
  EXPECT_TRUE(spec_mismatches(r, training_target_scene()).empty());
  force_scene.chaser.actuator = ActuatorMode::Force;
  EXPECT_FALSE(spec_mismatches(r, force_scene).empty());
}

// 300 steps of `model` from seeds 1 and 2: never lost, in view, finite values, near r* at the end.
void expect_holds_the_target(const std::string& model, const SceneSpec& scene) {
  const std::unique_ptr<Agent> agent = make_agent("dqn:" + model);
  Environment env(scene);
  for (std::uint64_t seed : {1u, 2u}) {
    int in_view = 0, with_q = 0;
    const int steps = testing::run_agent(env, *agent, seed, 300, [&](const StepResult& r) {
      in_view += r.info.in_view;
      const std::vector<double>& q = agent->telemetry().q_values;
      if (q.size() == 11 && std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); })) ++with_q;
      return true;
    });
    EXPECT_EQ(steps, 300) << "seed " << seed << ": the episode ended (target lost)";
    EXPECT_GE(in_view, 290) << "seed " << seed;
    EXPECT_EQ(with_q, steps) << "seed " << seed;
    // The mean error at the end is small: it holds the target near r*.
    EXPECT_LT(env.last().info.error_m, 2.0) << "seed " << seed;
  }
}

TEST(ShippedModel, KeepsATrainingTargetInViewWithFiniteActionValues) {
  expect_holds_the_target(kShippedModel, training_target_scene());
}

TEST(ShippedStudent, HoldsATrainingTargetUnderBlurFourAndASideLitSky) {
  // Conditions the paper's model was never trained for (issue 30's robustness goals).
  SceneSpec scene = training_target_scene();
  scene.perturbations.blur_level = 4;
  scene.lighting.emplace();
  scene.lighting->sun_azimuth_deg = 90;
  expect_holds_the_target(kStudentModel, scene);
}

}  // namespace
}  // namespace avt
