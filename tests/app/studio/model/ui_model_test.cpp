// The UI model: editor edits change the draft (not the running scene), a reset applies them,
// refused edits carry the engine's own message, and keys and buttons become the right commands.
#include "app/studio/model/ui_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/studio/input/keyboard_shortcuts.h"
#include "app/studio/model/scene_edits.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/test_scenes.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace avt {
namespace {

using testing::box_scene;

UiModel make_model() { return UiModel(box_scene(), "manual", std::filesystem::temp_directory_path()); }

// Applies one intent and returns what it asked of the world.
UiEffects apply_intent(UiModel& model, const UiIntent& intent) {
  UiEffects effects;
  model.apply(intent, effects);
  return effects;
}

template <typename T>
const T* only_command(const UiEffects& e) {
  if (e.sim.size() != 1) return nullptr;
  return std::get_if<T>(&e.sim[0]);
}

TEST(UiModel, EditorEditChangesTheDraftButNotTheRunningScene) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  edited.targets[0].initial.p_C_T_m = {1, 0, 6};
  const UiEffects e = apply_intent(model, ui::EditScene{edited});
  EXPECT_TRUE(e.sim.empty());
  EXPECT_TRUE(model.draft_pending());
  EXPECT_EQ(model.draft().targets[0].initial.p_C_T_m, Eigen::Vector3d(1, 0, 6));
  EXPECT_EQ(model.running().targets[0].initial.p_C_T_m, Eigen::Vector3d(0, 0, 5));
}

TEST(UiModel, ResetSendsTheEditedSceneOnceAndThenOnlyTheSeed) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  add_mesh_target(edited, testing::testdata("box.obj"));
  apply_intent(model, ui::EditScene{edited});
  const UiEffects first = apply_intent(model, ui::ResetEpisode{});
  const auto* reset = only_command<sim::Reset>(first);
  ASSERT_NE(reset, nullptr);
  ASSERT_TRUE(reset->scene.has_value());
  EXPECT_EQ(reset->scene->targets.size(), 2u);
  EXPECT_FALSE(model.draft_pending());
  EXPECT_EQ(model.running().targets.size(), 2u);
  // Nothing edited since: a plain new episode.
  const UiEffects again_effects = apply_intent(model, ui::ResetEpisode{});
  const auto* again = only_command<sim::Reset>(again_effects);
  ASSERT_NE(again, nullptr);
  EXPECT_FALSE(again->scene.has_value());
}

TEST(UiModel, RefusedEditCarriesTheCliMessageAndIsNeverSent) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  edited.camera.fov_x_deg = 500;
  apply_intent(model, ui::EditScene{edited});
  // The very text `avt scene validate` prints for the same field.
  std::string cli_message;
  try {
    scene_from_json(scene_to_json(edited), edited.source_file.string());
  } catch (const InputError& e) {
    cli_message = std::string("error: ") + e.what();
  }
  ASSERT_FALSE(cli_message.empty());
  EXPECT_EQ(model.draft_refusal(), cli_message);
  EXPECT_NE(cli_message.find("$.camera.fov_x_deg"), std::string::npos);
  const UiEffects e = apply_intent(model, ui::ResetEpisode{});
  EXPECT_TRUE(e.sim.empty());
  EXPECT_TRUE(model.message_is_error());
  EXPECT_EQ(model.message(), cli_message);
}

TEST(UiModel, SceneTheSimulationRefusesStaysPending) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  edited.targets[0].mesh_path = "missing.obj";  // fields are fine; the mesh is not
  apply_intent(model, ui::EditScene{edited});
  apply_intent(model, ui::ResetEpisode{});
  EXPECT_FALSE(model.draft_pending());
  model.scene_refused();
  EXPECT_TRUE(model.draft_pending());
  EXPECT_EQ(model.running().targets[0].mesh_path, "box.obj");
}

TEST(UiModel, RemovingTheLastTargetIsRefusedLikeAnEmptySceneFile) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  remove_target(edited, 0);
  apply_intent(model, ui::EditScene{edited});
  EXPECT_NE(model.draft_refusal().find("$.targets: needs at least one target"), std::string::npos);
}

TEST(UiModel, RevertRestoresTheRunningScene) {
  UiModel model = make_model();
  SceneSpec edited = model.draft();
  edited.name = "renamed";
  apply_intent(model, ui::EditScene{edited});
  apply_intent(model, ui::RevertScene{});
  EXPECT_FALSE(model.draft_pending());
  EXPECT_EQ(model.draft().name, "test_box");
}

TEST(UiModel, MotionPresetTumbleTurnsTumblingOn) {
  TargetSpec target;
  set_motion_preset(target, MotionPreset::Tumble);
  EXPECT_EQ(target.motion, MotionPreset::Tumble);
  EXPECT_TRUE(target.tumble);
  set_motion_preset(target, MotionPreset::Left);
  EXPECT_EQ(target.motion, MotionPreset::Left);
}

TEST(UiModel, SpaceTogglesPlayAndRightStepsOnlyWhilePaused) {
  UiModel model = make_model();
  std::vector<UiIntent> intents;
  intents_from_keys({{GLFW_KEY_RIGHT, true}, {GLFW_KEY_SPACE, true}, {GLFW_KEY_RIGHT, true}}, false, intents);
  ASSERT_EQ(intents.size(), 3u);
  UiEffects e;
  for (const UiIntent& i : intents) model.apply(i, e);
  ASSERT_EQ(e.sim.size(), 2u);  // the second Right came while playing
  EXPECT_TRUE(std::holds_alternative<sim::Step>(e.sim[0]));
  ASSERT_TRUE(std::holds_alternative<sim::Play>(e.sim[1]));
  EXPECT_TRUE(std::get<sim::Play>(e.sim[1]).playing);
  EXPECT_TRUE(model.playing());
}

TEST(UiModel, TeleopReleasesPassEvenWhileTyping) {
  std::vector<UiIntent> intents;
  intents_from_keys({{GLFW_KEY_W, true}, {GLFW_KEY_SPACE, true}, {GLFW_KEY_W, false}}, true, intents);
  ASSERT_EQ(intents.size(), 1u);
  const auto* key = std::get_if<ui::TeleopKey>(&intents[0]);
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->key, ManualKey::W);
  EXPECT_FALSE(key->down);
}

TEST(UiModel, HeldTeleopKeyBecomesPressAndRelease) {
  UiModel model = make_model();
  std::vector<UiIntent> intents;
  intents_from_keys({{GLFW_KEY_D, true}}, false, intents);
  const UiEffects press_effects = apply_intent(model, intents.at(0));
  const auto* press = only_command<sim::TeleopKey>(press_effects);
  ASSERT_NE(press, nullptr);
  EXPECT_EQ(press->key, ManualKey::D);
  EXPECT_TRUE(press->down);
}

TEST(UiModel, SwitchingTheAgentIsSentLive) {
  UiModel model = make_model();
  const UiEffects c_effects = apply_intent(model, ui::SwitchAgent{"pbvs:kcf"});
  const auto* c = only_command<sim::SwitchAgent>(c_effects);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->spec, "pbvs:kcf");
  EXPECT_EQ(model.agent_spec(), "pbvs:kcf");
}

TEST(UiModel, FollowsASimulationThatPausedItselfOrKeptItsAgent) {
  UiModel model = make_model();
  apply_intent(model, ui::TogglePlay{});
  apply_intent(model, ui::SwitchAgent{"bogus"});
  model.follow_simulation(false, "manual");
  EXPECT_FALSE(model.playing());
  EXPECT_EQ(model.agent_spec(), "manual");
  // Space now starts it again, instead of pausing a paused simulation.
  const UiEffects e = apply_intent(model, ui::TogglePlay{});
  const auto* play = only_command<sim::Play>(e);
  ASSERT_NE(play, nullptr);
  EXPECT_TRUE(play->playing);
}

TEST(UiModel, LoadingABadSceneFileReportsItLikeTheCliAndKeepsTheDraft) {
  UiModel model = make_model();
  apply_intent(model, ui::LoadScene{testing::testdata("cli/bad_fov_range.json")});
  EXPECT_TRUE(model.message_is_error());
  EXPECT_NE(model.message().find("bad_fov_range.json"), std::string::npos);
  EXPECT_EQ(model.draft().name, "test_box");
}

TEST(UiModel, SavingKeepsRelativeMeshesFindable) {
  UiModel model = make_model();  // box.obj relative to tests/testdata
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("avt_studio_save_test-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / "saved.json";
  apply_intent(model, ui::SaveScene{file});
  ASSERT_FALSE(model.message_is_error()) << model.message();
  const SceneSpec loaded = load_scene(file);
  const std::filesystem::path mesh = folder / loaded.targets[0].mesh_path;
  EXPECT_TRUE(std::filesystem::exists(mesh)) << mesh;
  std::filesystem::remove_all(folder);
}

TEST(UiModel, RecordingsAndScreenshotsAreNumberedInTheOutputFolder) {
  UiModel model = make_model();
  const UiEffects shot = apply_intent(model, ui::TakeScreenshot{});
  ASSERT_EQ(shot.screenshots.size(), 1u);
  EXPECT_EQ(shot.screenshots[0].filename(), "screenshot-001.png");
  const UiEffects video_effects = apply_intent(model, ui::RecordCamera{true});
  const auto* video = only_command<sim::CameraVideo>(video_effects);
  ASSERT_NE(video, nullptr);
  ASSERT_TRUE(video->path.has_value());
  EXPECT_EQ(video->path->filename(), "camera-001.mp4");
  const UiEffects stop_effects = apply_intent(model, ui::RecordCamera{false});
  const auto* stop = only_command<sim::CameraVideo>(stop_effects);
  ASSERT_NE(stop, nullptr);
  EXPECT_FALSE(stop->path.has_value());
  const UiEffects window = apply_intent(model, ui::RecordWindow{true});
  ASSERT_TRUE(window.start_window_video.has_value());
  EXPECT_EQ(window.start_window_video->filename(), "window-001.mp4");
}

TEST(UiModel, OrbitChangesReachTheSimulationOnlyWhenTheyChangeSomething) {
  UiModel model = make_model();
  EXPECT_TRUE(apply_intent(model, ui::SetOrbit{model.orbit()}).sim.empty());
  OrbitCamera orbit = model.orbit();
  orbit.zoom(1);
  const UiEffects effects = apply_intent(model, ui::SetOrbit{orbit});
  EXPECT_NE(only_command<sim::Observer>(effects), nullptr);
}

}  // namespace
}  // namespace avt
