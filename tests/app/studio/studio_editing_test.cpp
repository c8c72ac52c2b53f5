// Scene edits in `avt studio --offscreen` driven by UI scripts: undo (Ctrl+Z) and redo
// (Ctrl+Shift+Z) round-trip a sequence of edits made with the editor's widgets back to the
// same SceneSpec, and the history list says what each edit changed. Runs build/bin/avt.
#include <algorithm>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

Eigen::Vector3d vec(const nlohmann::json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

// The centre of a named spot or widget in the status file, px.
Eigen::Vector2d centre_of(const nlohmann::json& status, const std::string& name) {
  const nlohmann::json& r = status["widgets"][name];
  return {r[0].get<double>() + r[2].get<double>() / 2, r[1].get<double>() + r[3].get<double>() / 2};
}

TEST(StudioEditing, DraggingATargetMovesItUnderTheMouseInThePlaneFacingTheView) {
  const fs::path dir = testing::fresh_dir("studio_drag");
  // The view before (follow off, so it stays put) and after: a left drag by (60, -20) px,
  // then a right drag of 40 px from the moved target (its initial velocity).
  const nlohmann::json before = status_after("drag_none.json", dir / "before");
  const nlohmann::json after = status_after("drag_target.json", dir / "after");
  const Eigen::Vector2d moved_px = centre_of(after, "observer/target-0") - centre_of(before, "observer/target-0");
  EXPECT_NEAR(moved_px.x(), 60, 1.5);
  EXPECT_NEAR(moved_px.y(), -20, 1.5);
  // In metres: the pixels at the target's depth in the observer, in the plane facing it.
  const nlohmann::json& o = before["observer"];
  const Eigen::Vector3d z_O = vec(o["z_axis_I"]);
  const Eigen::Vector3d p0_I = vec(before["sim"]["target_p_I_m"]), p1_I = vec(after["sim"]["target_p_I_m"]);
  const double depth_m = (p0_I - vec(o["p_I_m"])).dot(z_O);
  const double scale = before["widgets"]["observer/view"][2].get<double>() / o["width_px"].get<double>();
  const double metres_per_px = depth_m / (o["fx_px"].get<double>() * scale);
  EXPECT_NEAR((p1_I - p0_I).norm(), std::hypot(60.0, 20.0) * metres_per_px, 0.02 * (p1_I - p0_I).norm());
  EXPECT_NEAR((p1_I - p0_I).dot(z_O), 0, 1e-3);
  // The start in the scene is where it was dropped, fixed; the speed is the arrow's length
  // over one second.
  const nlohmann::json& initial = after["ui"]["draft"]["targets"][0]["initial"];
  EXPECT_FALSE(initial["random"].get<bool>());
  EXPECT_LT((vec(initial["p_C_T_m"]) - vec(after["sim"]["p_C_T_m"])).norm(), 1e-4);
  EXPECT_NEAR(vec(initial["v_C_T_mps"]).norm(), 40 * metres_per_px, 0.03 * 40 * metres_per_px);
  // Two edits, undoable like any other.
  EXPECT_EQ(after["ui"]["history"]["labels"].size(), 3u);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(StudioEditing, CtrlDragPushesTheTargetAndTheTrajectoryRecordsThePush) {
  const fs::path dir = testing::fresh_dir("studio_push");
  // Held for five single steps, then let go for two (tests/testdata/studio/push_target.json).
  const nlohmann::json status = status_after("push_target.json", dir);
  std::ifstream in(dir / "out" / "trajectory-001.csv");
  std::string line;
  std::getline(in, line);
  // The push columns by name: trajectory.csv gains columns after them (the chaser's attitude).
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t push_x_column = column("push_x_N"), target_x_column = column("target_x_m");
  ASSERT_LT(push_x_column, header.size()) << line;
  ASSERT_LT(target_x_column, header.size()) << line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 8u);
  const auto push_x = [&](const std::vector<double>& r) { return r[push_x_column]; };
  for (int k = 1; k <= 5; ++k) EXPECT_GT(std::abs(push_x(rows[k])), 1.0) << "step " << k;
  for (int k : {0, 6, 7}) EXPECT_EQ(push_x(rows[k]), 0.0) << "step " << k;
  // Impulse = momentum: after the push the target coasts at sum(F dt) / m (100 kg, 0.1 s steps).
  double impulse_x = 0;
  for (int k = 1; k <= 5; ++k) impulse_x += push_x(rows[k]) * 0.1;
  const double v_x = (rows[7][target_x_column] - rows[6][target_x_column]) / 0.1;
  EXPECT_NEAR(v_x, impulse_x / 100.0, 0.01 * std::abs(impulse_x / 100.0));
  EXPECT_EQ(vec(status["sim"]["push_I_N"]).norm(), 0.0);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace avt
