// Scene edits in `avt studio --offscreen` driven by UI scripts: undo (Ctrl+Z) and redo
// (Ctrl+Shift+Z) round-trip a sequence of edits made with the editor's widgets back to the
// same SceneSpec, and the history list says what each edit changed. Runs build/bin/avt.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/studio/model/scene_edits.h"
#include "engine/scene/scene_json.h"
#include "tests/app/studio/child_process.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";
const std::string kScene = "tests/testdata/studio/scene.json";

// The studio's status at the end of `script` (a file of tests/testdata/studio).
nlohmann::json status_after(const std::string& script, const fs::path& dir) {
  const std::vector<std::string> args = {"studio", kScene, "--offscreen", "--ui-script",
                                         "tests/testdata/studio/" + script, "--out", (dir / "out").string(),
                                         "--status-file", (dir / "status.json").string()};
  testing::ChildProcess studio(kAvt, args, dir / "capture", {}, AVT_SOURCE_DIR);
  EXPECT_EQ(studio.wait(180), 0) << studio.err();
  return nlohmann::json::parse(testing::read_text(dir / "status.json"));
}

// The scene file with the three edits the scripts make through the editor.
SceneSpec edited_scene() {
  SceneSpec scene = load_scene(fs::path(AVT_SOURCE_DIR) / kScene);
  set_motion_preset(scene.targets[0], MotionPreset::Left);
  scene.targets[0].tumble = true;
  scene.targets[0].initial.random = true;
  return scene;
}

TEST(StudioEditing, UndoingEveryEditGivesBackTheSceneAsLoaded) {
  const fs::path dir = testing::fresh_dir("studio_undo_all");
  const nlohmann::json status = status_after("undo_all.json", dir);
  EXPECT_EQ(status["ui"]["draft"], scene_to_json(load_scene(fs::path(AVT_SOURCE_DIR) / kScene)));
  EXPECT_FALSE(status["ui"]["unsaved_edits"].get<bool>());
  // Three edits, each named by the field it changed; the draft is back at the start.
  const nlohmann::json expected = {"start", "targets[0].motion", "targets[0].tumble", "targets[0].initial.random"};
  EXPECT_EQ(status["ui"]["history"]["labels"], expected);
  EXPECT_EQ(status["ui"]["history"]["current"], 0);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(StudioEditing, RedoingEveryUndoneEditGivesBackTheEditedScene) {
  const fs::path dir = testing::fresh_dir("studio_undo_redo");
  const nlohmann::json status = status_after("undo_redo.json", dir);
  EXPECT_EQ(status["ui"]["draft"], scene_to_json(edited_scene()));
  EXPECT_TRUE(status["ui"]["unsaved_edits"].get<bool>());
  EXPECT_EQ(status["ui"]["history"]["current"], 3);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace avt
