// Edits of the sky alone (lighting, sensors) reach the running episode at once as
// sim::ChangeSky; any other edit waits for the reset, and a sky edit made while it waits
// waits with it. Undo and redo of a sky edit are live too.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/studio/model/ui_model.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

UiModel model_of(const SceneSpec& scene) { return UiModel(scene, "manual", std::filesystem::temp_directory_path()); }

int change_sky_count(const UiEffects& e) {
  int n = 0;
  for (const SimCommand& c : e.sim) n += std::holds_alternative<sim::ChangeSky>(c);
  return n;
}

TEST(LiveSkyEdit, LightingEditIsSentToTheRunningEpisodeAtOnce) {
  UiModel model = model_of(testing::box_scene());
  SceneSpec edited = model.draft();
  edited.lighting.emplace();
  edited.lighting->sun_azimuth_deg = 170;
  UiEffects e;
  model.apply(ui::EditScene{edited}, e);
  ASSERT_EQ(change_sky_count(e), 1);
  EXPECT_EQ(std::get<sim::ChangeSky>(e.sim[0]).scene.lighting->sun_azimuth_deg, 170);
  EXPECT_FALSE(model.draft_pending());
  EXPECT_TRUE(model.running().lighting.has_value());
  // Undo is live too: the running scene loses the block again.
  UiEffects undo;
  model.apply(ui::Undo{}, undo);
  EXPECT_EQ(change_sky_count(undo), 1);
  EXPECT_FALSE(model.running().lighting.has_value());
}

TEST(LiveSkyEdit, SensorEditIsLiveAndOtherEditsWaitForTheReset) {
  UiModel model = model_of(testing::box_scene());
  SceneSpec sensors = model.draft();
  sensors.sensors.camera.enabled = true;
  UiEffects e;
  model.apply(ui::EditScene{sensors}, e);
  EXPECT_EQ(change_sky_count(e), 1);
  // A camera edit waits; a lighting edit on top of it waits with it.
  SceneSpec camera = model.draft();
  camera.camera.fov_x_deg = 50;
  UiEffects pending;
  model.apply(ui::EditScene{camera}, pending);
  camera.lighting.emplace();
  model.apply(ui::EditScene{camera}, pending);
  EXPECT_EQ(change_sky_count(pending), 0);
  EXPECT_TRUE(model.draft_pending());
  EXPECT_FALSE(model.running().lighting.has_value());
}

TEST(LiveSkyEdit, RefusedLightingIsNeverSent) {
  UiModel model = model_of(testing::box_scene());
  SceneSpec edited = model.draft();
  edited.lighting.emplace();
  edited.lighting->sun_direction_I = {0, 2, 0};  // not a unit vector
  UiEffects e;
  model.apply(ui::EditScene{edited}, e);
  EXPECT_EQ(change_sky_count(e), 0);
  EXPECT_FALSE(model.draft_refusal().empty());
}

}  // namespace
}  // namespace avt
