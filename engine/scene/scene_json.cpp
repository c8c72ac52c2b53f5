#include "engine/scene/scene_json.h"

#include <fstream>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/scene/enum_names.h"

namespace avt {

namespace {

// Generous physical bounds: wide enough for any study, tight enough to catch typos.
constexpr double kMaxCoordinateM = 1000.0;
constexpr double kMaxSpeedMps = 100.0;
constexpr double kMaxSpinDegps = 360.0;

void read_chaser(JsonReader in, ChaserSpec& c) {
  in.number("mass_kg", c.mass_kg, 1.0, 1e5);
  in.choice("actuator", c.actuator, actuator_names());
  in.choice("action_space", c.action_space, action_space_names());
  in.number("max_force_n", c.max_force_n, 0.0, 1e4);
  in.number("max_speed_mps", c.max_speed_mps, 0.0, kMaxSpeedMps);
  in.number("position_step_m", c.position_step_m, 0.0, 10.0);
  in.vec3("size_m", c.size_m, 0.05, 20.0);
  in.reject_unknown_keys();
}

void read_camera(JsonReader in, CameraSpec& c) {
  in.integer("width_px", c.width_px, 16, 4096);
  in.integer("height_px", c.height_px, 16, 4096);
  in.number("fov_x_deg", c.fov_x_deg, 1.0, 170.0);
  in.number("fov_y_deg", c.fov_y_deg, 1.0, 170.0);
  in.number("near_m", c.near_m, 0.001, 100.0);
  in.number("far_m", c.far_m, 0.01, 10000.0);
  if (c.far_m <= c.near_m) in.fail("far_m", "must be greater than near_m");
  in.reject_unknown_keys();
}

void read_initial(JsonReader in, InitialStateSpec& s) {
  in.boolean("random", s.random);
  in.vec3("p_C_T_m", s.p_C_T_m, -kMaxCoordinateM, kMaxCoordinateM);
  in.vec3("v_C_T_mps", s.v_C_T_mps, -kMaxSpeedMps, kMaxSpeedMps);
  in.vec3("attitude_deg", s.attitude_deg, -360.0, 360.0);
  in.vec3("w_T_degps", s.w_T_degps, -kMaxSpinDegps, kMaxSpinDegps);
  in.number("position_std_xy_m", s.position_std_xy_m, 0.0, 100.0);
  in.number("depth_min_m", s.depth_min_m, 0.0, kMaxCoordinateM);
  in.number("depth_max_m", s.depth_max_m, 0.0, kMaxCoordinateM);
  in.number("velocity_std_mps", s.velocity_std_mps, 0.0, 10.0);
  in.number("max_spin_degps", s.max_spin_degps, 0.0, kMaxSpinDegps);
  if (s.depth_max_m < s.depth_min_m) in.fail("depth_max_m", "must be >= depth_min_m");
  in.reject_unknown_keys();
}

TargetSpec read_target(JsonReader in) {
  TargetSpec t;
  in.string("model", t.model);
  in.string("mesh_path", t.mesh_path);
  if (t.model.empty() == t.mesh_path.empty())
    in.fail("model", "give exactly one of \"model\" (a library name) or \"mesh_path\"");
  in.number("scale", t.scale, 1e-3, 1e3);
  in.number("mass_kg", t.mass_kg, 1e-3, 1e9);
  in.boolean("tumble", t.tumble);
  in.choice("motion", t.motion, motion_names());
  in.number("motion_speed_mps", t.motion_speed_mps, 0.0, kMaxSpeedMps);
  if (auto initial = in.object("initial")) read_initial(*initial, t.initial);
  in.reject_unknown_keys();
  return t;
}

void read_perturbations(JsonReader in, PerturbationSpec& p) {
  in.boolean("actuator_noise", p.actuator_noise);
  in.number("noise_std", p.noise_std, 0.0, 2.0);
  in.boolean("time_delay", p.time_delay);
  in.number("max_delay_s", p.max_delay_s, 0.0, 5.0);
  in.integer("blur_level", p.blur_level, 0, 4);
  in.reject_unknown_keys();
}

void read_episode(JsonReader in, EpisodeSpec& e) {
  in.number("control_period_s", e.control_period_s, 0.001, 10.0);
  in.integer("substeps", e.substeps, 1, 1000);
  in.vec3("r_star_m", e.r_star_m, -kMaxCoordinateM, kMaxCoordinateM);
  in.number("lambda", e.lambda, 0.0, 100.0);
  in.number("in_view_reward", e.in_view_reward, -1e3, 1e3);
  in.number("out_of_view_reward", e.out_of_view_reward, -1e3, 1e3);
  in.number("lost_distance_m", e.lost_distance_m, 0.0, kMaxCoordinateM);
  in.integer("patience_steps", e.patience_steps, 10, 20);
  in.integer("max_steps", e.max_steps, 1, 1000000);
  in.reject_unknown_keys();
}

void read_mesh_import(JsonReader in, MeshImportLimits& m) {
  in.number("memory_mb", m.memory_mb, 16.0, 1e6);
  in.number("time_s", m.time_s, 0.1, 3600.0);
  in.number("output_mb", m.output_mb, 1.0, 1e6);
  in.reject_unknown_keys();
}

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

SceneSpec scene_from_json(const nlohmann::json& document, const std::string& file_label) {
  SceneSpec scene;
  JsonReader in(document, file_label, "$");
  in.string("name", scene.name);
  in.unsigned_integer("seed", scene.seed);
  if (auto c = in.object("chaser")) read_chaser(*c, scene.chaser);
  if (auto c = in.object("camera")) read_camera(*c, scene.camera);
  for (const auto& [element, path] : in.array("targets"))
    scene.targets.push_back(read_target(JsonReader(*element, file_label, path)));
  if (scene.targets.empty()) in.fail("targets", "needs at least one target");
  if (auto p = in.object("perturbations")) read_perturbations(*p, scene.perturbations);
  if (auto e = in.object("episode")) read_episode(*e, scene.episode);
  if (auto m = in.object("mesh_import")) read_mesh_import(*m, scene.mesh_import);
  in.reject_unknown_keys();
  return scene;
}

nlohmann::json scene_to_json(const SceneSpec& s) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetSpec& t : s.targets) {
    const InitialStateSpec& i = t.initial;
    nlohmann::json target = {
        {"scale", t.scale}, {"mass_kg", t.mass_kg}, {"tumble", t.tumble},
        {"motion", to_string(t.motion)}, {"motion_speed_mps", t.motion_speed_mps},
        {"initial",
         {{"random", i.random}, {"p_C_T_m", vec_json(i.p_C_T_m)},
          {"v_C_T_mps", vec_json(i.v_C_T_mps)}, {"attitude_deg", vec_json(i.attitude_deg)},
          {"w_T_degps", vec_json(i.w_T_degps)}, {"position_std_xy_m", i.position_std_xy_m},
          {"depth_min_m", i.depth_min_m}, {"depth_max_m", i.depth_max_m},
          {"velocity_std_mps", i.velocity_std_mps}, {"max_spin_degps", i.max_spin_degps}}}};
    if (!t.model.empty()) target["model"] = t.model;
    if (!t.mesh_path.empty()) target["mesh_path"] = t.mesh_path;
    targets.push_back(target);
  }
  const ChaserSpec& c = s.chaser;
  const CameraSpec& k = s.camera;
  const PerturbationSpec& p = s.perturbations;
  const EpisodeSpec& e = s.episode;
  return {
      {"name", s.name},
      {"seed", s.seed},
      {"chaser",
       {{"mass_kg", c.mass_kg}, {"actuator", to_string(c.actuator)},
        {"action_space", to_string(c.action_space)},
        {"max_force_n", c.max_force_n}, {"max_speed_mps", c.max_speed_mps},
        {"position_step_m", c.position_step_m}, {"size_m", vec_json(c.size_m)}}},
      {"camera",
       {{"width_px", k.width_px}, {"height_px", k.height_px}, {"fov_x_deg", k.fov_x_deg},
        {"fov_y_deg", k.fov_y_deg}, {"near_m", k.near_m}, {"far_m", k.far_m}}},
      {"targets", targets},
      {"perturbations",
       {{"actuator_noise", p.actuator_noise}, {"noise_std", p.noise_std},
        {"time_delay", p.time_delay}, {"max_delay_s", p.max_delay_s},
        {"blur_level", p.blur_level}}},
      {"episode",
       {{"control_period_s", e.control_period_s}, {"substeps", e.substeps},
        {"r_star_m", vec_json(e.r_star_m)}, {"lambda", e.lambda},
        {"in_view_reward", e.in_view_reward}, {"out_of_view_reward", e.out_of_view_reward},
        {"lost_distance_m", e.lost_distance_m}, {"patience_steps", e.patience_steps},
        {"max_steps", e.max_steps}}},
      {"mesh_import",
       {{"memory_mb", s.mesh_import.memory_mb}, {"time_s", s.mesh_import.time_s},
        {"output_mb", s.mesh_import.output_mb}}},
  };
}

SceneSpec load_scene(const std::filesystem::path& path) {
  SceneSpec scene = scene_from_json(read_json_file(path, "scene file"), path.string());
  scene.source_file = path;
  return scene;
}

void save_scene(const SceneSpec& scene, const std::filesystem::path& path) {
  write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
}


}  // namespace avt
