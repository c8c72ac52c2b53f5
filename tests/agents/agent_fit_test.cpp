// Where an agent meets a scene: the declared requirements against the scene's chaser and
// camera, and the one loop refusing a misfit before the episode starts.
#include "agents/agent_fit.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "agents/agent_loop.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

// Needs a position chaser with 0.5 m steps and the paper's 256 px, 60 deg, 20 m camera.
class PositionModelStandIn : public Agent {
 public:
  std::string name() const override { return "stand-in"; }
  void reset(const AgentContext&) override {}
  ChaserCommand act(const Observation&) override { return {}; }
  AgentRequirements requirements() const override {
    AgentRequirements r;
    r.declared_by = "model m.avtdqn";
    r.actuator = ActuatorMode::Position;
    r.action_scale = 0.5;
    r.camera = CameraSpec{};
    return r;
  }
};

SceneSpec position_scene() {
  SceneSpec scene;
  scene.source_file = "scene.json";
  scene.chaser.actuator = ActuatorMode::Position;
  return scene;
}

TEST(AgentFit, TheSceneItWasBuiltForFits) {
  PositionModelStandIn agent;
  EXPECT_TRUE(spec_mismatches(agent.requirements(), position_scene()).empty());
  EXPECT_NO_THROW(require_agent_fits(agent, position_scene()));
}

TEST(AgentFit, AnAgentWithoutRequirementsFitsAnyScene) {
  SceneSpec scene = position_scene();
  scene.chaser.actuator = ActuatorMode::Force;
  scene.camera.far_m = 50;
  EXPECT_TRUE(spec_mismatches(AgentRequirements{}, scene).empty());
}

TEST(AgentFit, AnotherActuatorIsAnInputErrorNamingBothSides) {
  PositionModelStandIn agent;
  SceneSpec scene = position_scene();
  scene.chaser.actuator = ActuatorMode::Force;
  try {
    require_agent_fits(agent, scene);
    FAIL() << "a force scene must refuse a position model";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.json");
    EXPECT_EQ(e.field(), "chaser.actuator");
    const std::string text = e.what();
    EXPECT_NE(text.find("\"force\""), std::string::npos) << text;
    EXPECT_NE(text.find("model m.avtdqn needs \"position\""), std::string::npos) << text;
    EXPECT_NE(text.find("--allow-mismatch"), std::string::npos) << text;
  }
}

// A model trained on 256 px frames fits a 64 px camera supersampled 4 times (the same rendered
// pixels), not one rendering 64 px directly.
TEST(AgentFit, TheRenderedSizeIsWhatMustAgree) {
  // Each mismatch as "field: scene / required".
  const auto mismatches = [](const SceneSpec& s) {
    std::vector<std::string> lines;
    for (const SpecMismatch& m : spec_mismatches(PositionModelStandIn().requirements(), s))
      lines.push_back(m.field + ": " + m.scene + " / " + m.required);
    return lines;
  };
  SceneSpec scene = position_scene();
  scene.camera.width_px = scene.camera.height_px = 64;
  scene.camera.supersample = 4;
  EXPECT_TRUE(mismatches(scene).empty());
  scene.camera.supersample = 1;
  EXPECT_EQ(mismatches(scene), (std::vector<std::string>{"camera.width_px/height_px: 64x64 px / 256x256 px"}));
  scene.camera.supersample = 2;
  EXPECT_EQ(mismatches(scene),
            (std::vector<std::string>{"camera.width_px/height_px: 128x128 px rendered / 256x256 px"}));
}

TEST(AgentFit, EveryDifferingFieldIsListedInOrder) {
  SceneSpec scene = position_scene();
  scene.chaser.position_step_m = 1.0;
  scene.camera.width_px = 128;
  scene.camera.fov_y_deg = 45;
  scene.camera.far_m = 30;
  const std::vector<SpecMismatch> found = spec_mismatches(PositionModelStandIn().requirements(), scene);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].field, "chaser.position_step_m");
  EXPECT_EQ(found[0].scene, "1 m");
  EXPECT_EQ(found[0].required, "0.5 m");
  EXPECT_EQ(found[1].field, "camera.width_px/height_px");
  EXPECT_EQ(found[2].field, "camera.fov_y_deg");
  EXPECT_EQ(found[3].field, "camera.far_m");
  EXPECT_EQ(found[3].required, "20 m");
}

TEST(AgentFit, TheDepthDivisorAloneIsCheckedWhenTheCameraIsUnknown) {
  AgentRequirements r;
  r.depth_far_m = 20;
  SceneSpec scene = position_scene();
  EXPECT_TRUE(spec_mismatches(r, scene).empty());
  scene.camera.far_m = 25;
  ASSERT_EQ(spec_mismatches(r, scene).size(), 1u);
  EXPECT_EQ(spec_mismatches(r, scene)[0].field, "camera.far_m");
}

TEST(AgentFit, AllowingTheMismatchReturnsTheLoggedLinesAndThenFits) {
  PositionModelStandIn agent;
  SceneSpec scene = position_scene();
  scene.chaser.actuator = ActuatorMode::Velocity;
  const std::vector<std::string> lines = check_agent_fits(agent, scene, /*allow_mismatch=*/true);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("chaser.actuator is \"velocity\""), std::string::npos) << lines[0];
  EXPECT_TRUE(agent.spec_mismatch_accepted());
  EXPECT_NO_THROW(require_agent_fits(agent, scene));
}

TEST(AgentFit, TheEpisodeLoopRefusesAMisfitBeforeItSteps) {
  SceneSpec scene = position_scene();
  scene.chaser.actuator = ActuatorMode::Force;
  TargetSpec target;
  target.mesh_path = AVT_SOURCE_DIR "/tests/testdata/box.obj";
  target.initial.random = false;
  scene.targets.push_back(target);
  Environment env(scene);
  PositionModelStandIn agent;
  EXPECT_THROW(run_episode(env, agent, 0, 5), InputError);
  agent.accept_spec_mismatch();
  EXPECT_EQ(run_episode(env, agent, 0, 5).length, 5);
}

}  // namespace
}  // namespace avt
