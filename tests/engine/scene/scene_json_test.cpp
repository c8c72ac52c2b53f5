#include "engine/scene/scene_json.h"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/io/input_error.h"
#include "engine/scene/scene_validation.h"

namespace avt {
namespace {

nlohmann::json minimal() { return nlohmann::json::parse(R"({"targets": [{"model": "asteroid_01"}]})"); }

TEST(SceneJson, DefaultsFollowThePaper) {
  const SceneSpec s = scene_from_json(minimal(), "mem");
  EXPECT_DOUBLE_EQ(s.chaser.mass_kg, 113.9);
  EXPECT_DOUBLE_EQ(s.chaser.max_force_n, 50);
  EXPECT_EQ(s.camera.width_px, 256);
  EXPECT_DOUBLE_EQ(s.camera.fov_x_deg, 60);
  EXPECT_DOUBLE_EQ(s.camera.far_m, 20);
  EXPECT_EQ(s.episode.r_star_m, Eigen::Vector3d(0, 0, 5));
  EXPECT_EQ(s.episode.patience_steps, 20);
  EXPECT_EQ(s.episode.max_steps, 1000);
}

TEST(SceneJson, SaveLoadRoundTripsWithoutLoss) {
  nlohmann::json doc = minimal();
  doc["seed"] = 77;
  doc["chaser"] = {{"actuator", "velocity"}, {"max_speed_mps", 3.25}};
  doc["targets"][0]["initial"] = {{"random", false}, {"p_C_T_m", {0.1, -0.2, 4.5}}, {"w_T_degps", {1.5, 0, 2}}};
  doc["targets"][0]["motion"] = "left";
  doc["perturbations"] = {{"blur_level", 3}, {"actuator_noise", true}};
  const SceneSpec a = scene_from_json(doc, "mem");
  const nlohmann::json saved = scene_to_json(a);
  const SceneSpec b = scene_from_json(saved, "mem");
  EXPECT_EQ(scene_to_json(b), saved);
  EXPECT_EQ(b.chaser.actuator, ActuatorMode::Velocity);
  EXPECT_EQ(b.targets[0].motion, MotionPreset::Left);
  EXPECT_EQ(b.targets[0].initial.p_C_T_m, Eigen::Vector3d(0.1, -0.2, 4.5));
  EXPECT_EQ(b.perturbations.blur_level, 3);
  EXPECT_EQ(b.seed, 77u);
}

// Each kind of bad input names the file and the JSON path.
void expect_error(const nlohmann::json& doc, const std::string& field_part, const std::string& message_part) {
  try {
    scene_from_json(doc, "bad.json");
    FAIL() << "no error for " << doc.dump();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_NE(e.field().find(field_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

// camera.supersample: 1 when absent (the render is the observation), read when given, and
// bounded so the rendered size stays within GL's limits.
TEST(SceneJson, SupersampleDefaultsToOneAndBoundsTheRenderedSize) {
  EXPECT_EQ(scene_from_json(minimal(), "mem").camera.supersample, 1);
  nlohmann::json doc = minimal();
  doc["camera"] = {{"width_px", 64}, {"height_px", 64}, {"supersample", 4}};
  EXPECT_EQ(scene_from_json(doc, "mem").camera.supersample, 4);
  doc["camera"] = {{"width_px", 4096}, {"supersample", 4}};
  expect_error(doc, "$.camera.supersample", "at most 8192 px");
  doc["camera"] = {{"supersample", 0}};
  expect_error(doc, "$.camera.supersample", "");
}

TEST(SceneJson, UnknownKeyIsRejectedWithItsPath) {
  nlohmann::json doc = minimal();
  doc["camera"] = {{"fov_degrees", 60}};
  expect_error(doc, "$.camera.fov_degrees", "unknown key");
}

TEST(SceneJson, OutOfRangeValueNamesTheRange) {
  nlohmann::json doc = minimal();
  doc["camera"] = {{"fov_x_deg", 200}};
  expect_error(doc, "$.camera.fov_x_deg", "not in [1");
  doc = minimal();
  doc["episode"] = {{"patience_steps", 5}};
  expect_error(doc, "$.episode.patience_steps", "[10, 20]");
  doc = minimal();
  doc["perturbations"] = {{"blur_level", 5}};
  expect_error(doc, "$.perturbations.blur_level", "[0, 4]");
}

TEST(SceneJson, WrongTypesAndEnumsAreRejected) {
  nlohmann::json doc = minimal();
  doc["chaser"] = {{"actuator", "thrusters"}};
  expect_error(doc, "$.chaser.actuator", "force, velocity, position");
  doc = minimal();
  doc["targets"][0]["initial"] = {{"p_C_T_m", {1, 2}}};
  expect_error(doc, "$.targets[0].initial.p_C_T_m", "array of 3");
  doc = minimal();
  doc["targets"] = nlohmann::json::array();
  expect_error(doc, "$.targets", "at least one target");
  doc = minimal();
  doc["targets"][0]["mesh_path"] = "x.obj";
  expect_error(doc, "$.targets[0].model", "exactly one");
}

TEST(SceneJson, MalformedFileGivesInputError) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "avt_malformed_scene.json";
  { std::ofstream(path) << "{\"targets\": [ "; }
  EXPECT_THROW(load_scene(path), InputError);
  EXPECT_THROW(load_scene("/nonexistent/scene.json"), InputError);
}

// The `lighting` and `randomisation` blocks (issue 29): optional, round-tripped, checked.
TEST(LightingJson, AbsentBlocksStayAbsentWhenSaved) {
  const SceneSpec s = scene_from_json(minimal(), "mem");
  EXPECT_FALSE(s.lighting);
  EXPECT_TRUE(s.randomisation.empty());
  const nlohmann::json saved = scene_to_json(s);
  EXPECT_FALSE(saved.contains("lighting"));
  EXPECT_FALSE(saved.contains("randomisation"));
}

TEST(LightingJson, BlockRoundTripsWithDefaultsFilledIn) {
  nlohmann::json doc = minimal();
  doc["lighting"] = {{"sun_azimuth_deg", 90},
                     {"irradiance", 1.3},
                     {"earth", {{"visible", true}, {"nadir_I", {0, 0, 1}}}},
                     {"eclipse", {{"start_s", 10}, {"end_s", 40}, {"penumbra_s", 4}}}};
  doc["randomisation"] = {{"lighting", {{"irradiance_min", 0.5}, {"irradiance_max", 2}}}};
  const SceneSpec a = scene_from_json(doc, "mem");
  ASSERT_TRUE(a.lighting);
  EXPECT_EQ(a.lighting->sun_azimuth_deg, 90);
  EXPECT_EQ(a.lighting->sun_elevation_deg, 17);
  EXPECT_EQ(a.lighting->earth.altitude_km, 500);
  EXPECT_EQ(a.lighting->earth.albedo, 0.3);
  EXPECT_EQ(a.lighting->eclipse.penumbra_s, 4);
  ASSERT_TRUE(a.randomisation.lighting);
  EXPECT_EQ(a.randomisation.lighting->irradiance_max, 2);
  const nlohmann::json saved = scene_to_json(a);
  EXPECT_EQ(scene_to_json(scene_from_json(saved, "mem")), saved);
  EXPECT_NO_THROW(validate_scene(a, "mem"));
}

TEST(LightingJson, BadValuesNameTheirField) {
  nlohmann::json doc = minimal();
  doc["lighting"] = {{"sun_direction_I", {1, 1, 0}}};
  expect_error(doc, "$.lighting.sun_direction_I", "unit vector");
  doc["lighting"] = {{"earth", {{"nadir_I", {0, 0, 0.5}}}}};
  expect_error(doc, "$.lighting.earth.nadir_I", "unit vector");
  doc["lighting"] = {{"sun_elevation_deg", 95}};
  expect_error(doc, "$.lighting.sun_elevation_deg", "out of range");
  doc["lighting"] = {{"eclipse", {{"start_s", 5}, {"end_s", 2}}}};
  expect_error(doc, "$.lighting.eclipse.end_s", ">= start_s");
  doc["lighting"] = {{"earth", {{"albedo", 1.5}}}};
  expect_error(doc, "$.lighting.earth.albedo", "out of range");
  doc["lighting"] = {{"sun", 1}};
  expect_error(doc, "$.lighting.sun", "unknown key");
  doc.erase("lighting");
  doc["randomisation"] = {{"lighting", {{"sun_azimuth_min_deg", 50}, {"sun_azimuth_max_deg", 10}}}};
  expect_error(doc, "$.randomisation.lighting.sun_azimuth_max_deg", ">= sun_azimuth_min_deg");
  doc["randomisation"] = {{"lighting", {{"earth_visible_probability", 2}}}};
  expect_error(doc, "$.randomisation.lighting.earth_visible_probability", "out of range");
  doc["randomisation"] = {{"sensors", {}}};
  expect_error(doc, "$.randomisation.sensors", "unknown key");
}

TEST(LightingJson, ValidatorChecksWhatTheReaderChecks) {
  SceneSpec s = scene_from_json(minimal(), "mem");
  s.lighting.emplace();
  s.lighting->earth.nadir_I = {0, 0.5, 0};
  try {
    validate_scene(s, "edited.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "$.lighting.earth.nadir_I");
  }
}

// The sky from the orbit (issue 31 item 3): `lighting.from_orbit`, `lighting.eclipse.model`,
// `orbit.sun_direction_E` and `orbit.date`, round-tripped and checked across the two blocks.
nlohmann::json orbit_lit() {
  nlohmann::json doc = minimal();
  doc["orbit"] = {{"model", "hcw"}, {"date", "2026-03-20T14:46:00Z"}};
  doc["lighting"] = {{"from_orbit", true}, {"eclipse", {{"model", "conical"}}}};
  return doc;
}

TEST(LightingJson, OrbitSkyFieldsRoundTrip) {
  const SceneSpec a = scene_from_json(orbit_lit(), "mem");
  ASSERT_TRUE(a.lighting);
  EXPECT_TRUE(a.lighting->from_orbit);
  EXPECT_EQ(a.lighting->eclipse.model, EclipseModel::Conical);
  EXPECT_EQ(a.orbit.date, "2026-03-20T14:46:00Z");
  const nlohmann::json saved = scene_to_json(a);
  EXPECT_EQ(saved["lighting"]["eclipse"]["model"], "conical");
  EXPECT_EQ(scene_to_json(scene_from_json(saved, "mem")), saved);
  EXPECT_NO_THROW(validate_scene(a, "mem"));
  // Without a date the key is not written (a sun vector instead).
  nlohmann::json vector_sun = orbit_lit();
  vector_sun["orbit"] = {{"model", "two_body"}, {"sun_direction_E", {-1, 0, 0}}};
  EXPECT_FALSE(scene_to_json(scene_from_json(vector_sun, "mem"))["orbit"].contains("date"));
  // The defaults: a scheduled eclipse and a fixed sky.
  nlohmann::json plain = minimal();
  plain["lighting"] = nlohmann::json::object();
  const SceneSpec p = scene_from_json(plain, "mem");
  EXPECT_FALSE(p.lighting->from_orbit);
  EXPECT_EQ(p.lighting->eclipse.model, EclipseModel::Schedule);
}

TEST(LightingJson, OrbitSkyNeedsAnOrbitAndASun) {
  nlohmann::json doc = orbit_lit();
  doc.erase("orbit");
  expect_error(doc, "$.lighting.from_orbit", "model hcw or two_body");
  doc = orbit_lit();
  doc["orbit"].erase("date");
  expect_error(doc, "$.lighting.from_orbit", "orbit.sun_direction_E or orbit.date");
  doc = orbit_lit();
  doc["lighting"].erase("from_orbit");
  expect_error(doc, "$.lighting.eclipse.model", "from_orbit");
  doc = orbit_lit();
  doc["lighting"]["eclipse"]["model"] = "umbral";
  expect_error(doc, "$.lighting.eclipse.model", "schedule, cylindrical, conical");
  for (const char* bad : {"2026-02-30", "2026-3-20", "2026-03-20T25:00:00Z", "20 March 2026", "2026-03-20T12:00:00Zx"}) {
    doc = orbit_lit();
    doc["orbit"]["date"] = bad;
    expect_error(doc, "$.orbit.date", "ISO 8601");
  }
  doc = orbit_lit();
  doc["orbit"]["sun_direction_E"] = {1, 1, 0};
  expect_error(doc, "$.orbit.sun_direction_E", "unit vector");
  // The validator (the studio's drafts) says the same.
  SceneSpec s = scene_from_json(orbit_lit(), "mem");
  s.orbit.model = OrbitModel::Free;
  try {
    validate_scene(s, "edited.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "$.lighting.from_orbit");
  }
}

}  // namespace
}  // namespace avt
