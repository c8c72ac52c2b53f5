// The observer's sun gizmo in `avt studio --offscreen`, driven by a UI script: a drag of
// (40, -20) px turns the sun by 40 x kSunDegPerPx of azimuth and 20 x kSunDegPerPx of
// elevation, as one undoable edit of the lighting block, and the running (paused) episode
// takes the new sun at once; the editor's orbital preset buttons set the motion. Runs
// build/bin/avt.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/studio/panels/sun_drag.h"
#include "engine/env/episode_lighting.h"
#include "tests/app/studio/child_process.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";

Eigen::Vector3d vec(const nlohmann::json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

// The studio's status at the end of `script` on `scene` (both in tests/testdata/studio).
nlohmann::json status_after(const std::string& scene, const std::string& script, const fs::path& dir) {
  const std::vector<std::string> args = {"studio", "tests/testdata/studio/" + scene, "--offscreen",
                                         "--ui-script", "tests/testdata/studio/" + script,
                                         "--out", (dir / "out").string(), "--status-file",
                                         (dir / "status.json").string()};
  testing::ChildProcess studio(kAvt, args, dir / "capture", {}, AVT_SOURCE_DIR);
  EXPECT_EQ(studio.wait(180), 0) << studio.err();
  return nlohmann::json::parse(testing::read_text(dir / "status.json"));
}

TEST(StudioSky, DraggingTheSunGizmoTurnsTheSunLiveByTheDraggedAngles) {
  const fs::path dir = testing::fresh_dir("studio_sun_drag");
  const nlohmann::json status = status_after("lit_scene.json", "sun_drag.json", dir);
  const nlohmann::json& lighting = status["ui"]["draft"]["lighting"];
  EXPECT_DOUBLE_EQ(lighting["sun_azimuth_deg"].get<double>(), 10 + 40 * kSunDegPerPx);
  EXPECT_DOUBLE_EQ(lighting["sun_elevation_deg"].get<double>(), 20 + 20 * kSunDegPerPx);
  // One edit, already running: nothing waits for a reset.
  EXPECT_EQ(status["ui"]["history"]["current"], 1);
  EXPECT_FALSE(status["ui"]["draft_pending"].get<bool>());
  EXPECT_EQ(status["sim"]["step"], 0) << "paused: no step, no reset";
  // The running episode's sun is the one of the new angles, from the line of sight at reset.
  const Eigen::Vector3d p_I_C0 = vec(status["sim"]["chaser_p_I_m"]) + Eigen::Vector3d(0, 0, ChaserSpec{}.size_m.z() / 2);
  const Eigen::Vector3d expected = sun_direction_from_line_of_sight(
      Eigen::Translation3d(p_I_C0) * Eigen::Isometry3d::Identity(), vec(status["sim"]["target_p_I_m"]), 30, 30);
  EXPECT_TRUE(vec(status["sim"]["sun_direction_I"]).isApprox(expected, 1e-6))
      << vec(status["sim"]["sun_direction_I"]).transpose() << " vs " << expected.transpose();
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(StudioSky, TheEditorSetsTheOrbitalMotionPresets) {
  const fs::path dir = testing::fresh_dir("studio_orbit_presets");
  const nlohmann::json status = status_after("scene.json", "orbit_presets.json", dir);
  EXPECT_EQ(status["ui"]["draft"]["targets"][0]["motion"], "ellipse");
  // Two clicks on the same field within a second: one edit.
  const nlohmann::json labels = {"start", "targets[0].motion"};
  EXPECT_EQ(status["ui"]["history"]["labels"], labels);
  EXPECT_TRUE(status["ui"]["draft_pending"].get<bool>()) << "motion waits for the reset";
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace avt
