#include "engine/scene/scene_fields.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "engine/io/input_error.h"
#include "engine/scene/scene_docs.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/scene_validation.h"

namespace avt {
namespace {

// The message scene_from_json gives for the scene as it would be saved, or "".
std::string message_via_json(const SceneSpec& s) {
  try {
    scene_from_json(scene_to_json(s), "draft");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string message_direct(const SceneSpec& s) {
  try {
    validate_scene(s, "draft");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

SceneSpec one_target_scene() {
  SceneSpec s;
  s.targets.emplace_back();
  s.targets[0].model = "asteroid_01";
  return s;
}

// Every key of every table appears once in a saved scene, and nothing else does: the tables
// and the writer cannot drift apart.
template <typename S>
std::set<std::string> table_keys() {
  std::set<std::string> keys;
  for (const SpecField<S>& f : spec_fields<S>()) EXPECT_TRUE(keys.insert(f.key).second) << f.key;
  return keys;
}

std::set<std::string> json_keys(const nlohmann::json& object, std::set<std::string> nested) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items())
    if (!nested.count(key)) keys.insert(key);
  return keys;
}

TEST(SceneFields, EachSavedKeyHasOneTableRow) {
  SceneSpec s = one_target_scene();
  s.targets[0].mesh_path = "m.obj";  // both strings set, so both are written
  const nlohmann::json j = scene_to_json(s);
  EXPECT_EQ(json_keys(j, {"chaser", "camera", "targets", "perturbations", "sensors", "episode", "mesh_import"}),
            table_keys<SceneSpec>());
  EXPECT_EQ(json_keys(j["sensors"], {"camera", "depth", "randomise"}), std::set<std::string>{});
  EXPECT_EQ(json_keys(j["sensors"]["camera"], {}), table_keys<CameraSensorSpec>());
  EXPECT_EQ(json_keys(j["sensors"]["depth"], {}), table_keys<DepthSensorSpec>());
  EXPECT_EQ(json_keys(j["sensors"]["randomise"], {}), table_keys<SensorRandomiseSpec>());
  EXPECT_EQ(json_keys(j["chaser"], {}), table_keys<ChaserSpec>());
  EXPECT_EQ(json_keys(j["camera"], {}), table_keys<CameraSpec>());
  EXPECT_EQ(json_keys(j["targets"][0], {"initial"}), table_keys<TargetSpec>());
  EXPECT_EQ(json_keys(j["targets"][0]["initial"], {}), table_keys<InitialStateSpec>());
  EXPECT_EQ(json_keys(j["perturbations"], {}), table_keys<PerturbationSpec>());
  EXPECT_EQ(json_keys(j["episode"], {}), table_keys<EpisodeSpec>());
  EXPECT_EQ(json_keys(j["mesh_import"], {}), table_keys<MeshImportLimits>());
}

TEST(SceneFields, EveryDefaultLiesInItsRange) {
  // A scene of defaults is valid: no initialiser sits outside its own table's range.
  EXPECT_EQ(message_direct(one_target_scene()), "");
}

TEST(SceneFields, BlurRangeIsReadFromTheTable) {
  EXPECT_EQ(spec_field(&PerturbationSpec::blur_level).min, 0);
  EXPECT_EQ(spec_field(&PerturbationSpec::blur_level).max, 4);
}

TEST(SceneValidation, GivesTheReadersMessageWithoutJson) {
  SceneSpec s = one_target_scene();
  s.camera.fov_x_deg = 500;
  EXPECT_EQ(message_direct(s), "draft: $.camera.fov_x_deg: out of range: 500.0 not in [1, 170]");
  EXPECT_EQ(message_direct(s), message_via_json(s));
  s = one_target_scene();
  s.episode.r_star_m.z() = std::nan("");
  EXPECT_EQ(message_direct(s), message_via_json(s));
  s = one_target_scene();
  s.targets[0].initial.depth_max_m = 1;  // below depth_min_m
  EXPECT_EQ(message_direct(s), "draft: $.targets[0].initial.depth_max_m: must be >= depth_min_m");
  s = one_target_scene();
  s.targets[0].model.clear();
  EXPECT_EQ(message_direct(s), message_via_json(s));
  s.targets.clear();
  EXPECT_EQ(message_direct(s), "draft: $.targets: needs at least one target");
}

TEST(SceneValidation, ChecksTheSensorsBlockLikeTheReader) {
  SceneSpec s = one_target_scene();
  s.sensors.depth.max_incidence_deg = 120;
  EXPECT_EQ(message_direct(s), "draft: $.sensors.depth.max_incidence_deg: out of range: 120.0 not in [0, 90]");
  EXPECT_EQ(message_direct(s), message_via_json(s));
  s = one_target_scene();
  s.sensors.randomise.gain_max = 0.1;  // below gain_min
  EXPECT_EQ(message_direct(s), "draft: $.sensors.randomise.gain_max: must be >= gain_min");
  EXPECT_EQ(message_direct(s), message_via_json(s));
  s = one_target_scene();
  s.sensors.camera.min_gain = 20;  // above max_gain
  EXPECT_EQ(message_direct(s), message_via_json(s));
}

TEST(SceneJson, SensorsRoundTripAndExposureIsReadByName) {
  SceneSpec s = one_target_scene();
  s.sensors.camera.enabled = true;
  s.sensors.camera.exposure = ExposureMode::Auto;
  s.sensors.depth.noise_k_per_m = 0.003;
  s.sensors.randomise.enabled = true;
  const nlohmann::json j = scene_to_json(s);
  EXPECT_EQ(j["sensors"]["camera"]["exposure"], "auto");
  const SceneSpec back = scene_from_json(j, "draft");
  EXPECT_TRUE(back.sensors.camera.enabled);
  EXPECT_EQ(back.sensors.camera.exposure, ExposureMode::Auto);
  EXPECT_EQ(back.sensors.depth.noise_k_per_m, 0.003);
  EXPECT_TRUE(back.sensors.randomise.enabled);
  nlohmann::json bad = j;
  bad["sensors"]["camera"]["exposure"] = "manual";
  EXPECT_THROW(scene_from_json(bad, "draft"), InputError);
  bad = j;
  bad["sensors"]["lidar"] = nlohmann::json::object();
  EXPECT_THROW(scene_from_json(bad, "draft"), InputError);
}

TEST(SceneValidation, ReportsTheFirstErrorInFileOrder) {
  SceneSpec s = one_target_scene();
  s.episode.max_steps = 0;
  s.camera.far_m = s.camera.near_m;
  s.perturbations.blur_level = 9;
  EXPECT_EQ(message_direct(s), "draft: $.camera.far_m: must be greater than near_m");
  EXPECT_EQ(message_direct(s), message_via_json(s));
}

TEST(SceneDocs, ReferenceTablesMatchTheFieldTables) {
  // Run `avt scene docs` to rewrite them after changing a table.
  std::ifstream file(std::string(AVT_SOURCE_DIR) + "/docs/scene-format.md");
  std::stringstream page;
  page << file.rdbuf();
  ASSERT_NE(page.str().find("<!-- scene-fields: episode -->"), std::string::npos);
  EXPECT_EQ(with_scene_field_tables(page.str()), page.str());
}

TEST(SceneDocs, RewritesAStaleBlock) {
  const std::string stale = "x\n<!-- scene-fields: perturbations -->\nold\n<!-- /scene-fields -->\ny\n";
  const std::string fresh = with_scene_field_tables(stale);
  EXPECT_NE(fresh.find("| `$.perturbations.blur_level` | integer | – | `0` | [0, 4] |"), std::string::npos);
  EXPECT_EQ(fresh.find("old"), std::string::npos);
  EXPECT_EQ(with_scene_field_tables(fresh), fresh);
  EXPECT_THROW(with_scene_field_tables("<!-- scene-fields: nope -->\n<!-- /scene-fields -->"), std::runtime_error);
}

}  // namespace
}  // namespace avt
