// The "trained_for" header of model files: written from the training scene, read back, and
// recovered from the recorded command in files written before it existed.
#include "agents/dqn/model_requirements.h"

#include <gtest/gtest.h>

#include "agents/dqn/dqn_agent.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

TEST(ModelRequirements, RoundTripThroughTheHeader) {
  SceneSpec scene;
  scene.chaser.actuator = ActuatorMode::Velocity;
  scene.chaser.max_speed_mps = 3;
  scene.camera.far_m = 30;
  const nlohmann::json header = {{"trained_for", to_json(requirements_of(scene))}};
  const AgentRequirements r = requirements_from_header(header, "m.avtdqn");
  EXPECT_EQ(r.declared_by, "model m.avtdqn");
  ASSERT_TRUE(r.actuator && r.action_scale && r.camera);
  EXPECT_EQ(*r.actuator, ActuatorMode::Velocity);
  EXPECT_EQ(*r.action_scale, 3);
  EXPECT_EQ(r.camera->width_px, 256);
  EXPECT_EQ(r.camera->far_m, 30);
}

// camera.supersample goes into the header only when set (older and default files keep their
// bytes) and comes back; a header without it reads as 1.
TEST(ModelRequirements, SupersampleIsRecordedOnlyWhenSet) {
  SceneSpec scene;
  EXPECT_FALSE(to_json(requirements_of(scene))["camera"].contains("supersample"));
  EXPECT_EQ(requirements_from_header({{"trained_for", to_json(requirements_of(scene))}}, "m").camera->supersample, 1);
  scene.camera.width_px = scene.camera.height_px = 64;
  scene.camera.supersample = 2;
  const nlohmann::json header = {{"trained_for", to_json(requirements_of(scene))}};
  EXPECT_EQ(header["trained_for"]["camera"]["supersample"], 2);
  EXPECT_EQ(requirements_from_header(header, "m").camera->supersample, 2);
}

TEST(ModelRequirements, AnOlderFileGivesTheActuatorOfItsCommandAndItsDepthDivisor) {
  const nlohmann::json header = {{"network", {{"depth_far_m", 20.0}}},
                                 {"info", {{"command", "avt train --net convnet --actuator position --seed 0"}}}};
  const AgentRequirements r = requirements_from_header(header, "old.avtdqn");
  ASSERT_TRUE(r.actuator);
  EXPECT_EQ(*r.actuator, ActuatorMode::Position);
  EXPECT_FALSE(r.camera);
  ASSERT_TRUE(r.depth_far_m);
  EXPECT_EQ(*r.depth_far_m, 20);
}

TEST(ModelRequirements, AMalformedTrainedForIsAnInputErrorNamingTheFile) {
  const nlohmann::json header = {{"trained_for", {{"actuator", "warp"}}}};
  try {
    requirements_from_header(header, "bad.avtdqn");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.avtdqn");
    EXPECT_EQ(e.field(), "trained_for.actuator");
  }
  EXPECT_THROW(requirements_from_header({{"trained_for", {{"camera", {{"width_px", "wide"}}}}}}, "bad.avtdqn"),
               InputError);
}

TEST(ModelRequirements, TheShippedModelDeclaresPositionModeAndATwentyMetreFarClip) {
  const DqnAgent agent(AVT_SOURCE_DIR "/assets/models/convnet_rgbd.avtdqn");
  const AgentRequirements r = agent.requirements();
  ASSERT_TRUE(r.actuator);
  EXPECT_EQ(*r.actuator, ActuatorMode::Position);
  const double far_m = r.camera ? r.camera->far_m : r.depth_far_m.value_or(0);
  EXPECT_EQ(far_m, 20);
}

}  // namespace
}  // namespace avt
