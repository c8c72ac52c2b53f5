#include "app/studio/model/scene_edits.h"

#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/scene_validation.h"

namespace avt {

namespace {
// Label for errors in a scene that never came from a file.
constexpr const char* kUnsavedLabel = "studio scene";
constexpr double kSpacingM = 2.0;  // m, sideways gap between added targets in C
}  // namespace

std::string scene_refusal(const SceneSpec& scene) {
  // The field tables and rules the CLI's parser applies to files, on the edited fields.
  const std::string label = scene.source_file.empty() ? kUnsavedLabel : scene.source_file.string();
  try {
    validate_scene(scene, label);
  } catch (const InputError& e) {
    return std::string("error: ") + e.what();
  }
  return "";
}

bool same_scene(const SceneSpec& a, const SceneSpec& b) {
  return a.source_file.parent_path() == b.source_file.parent_path() && scene_to_json(a) == scene_to_json(b);
}

namespace {
// A target with a fixed start beside the existing ones, at r*'s depth.
TargetSpec placed_target(const SceneSpec& scene) {
  TargetSpec target;
  target.initial.random = false;
  const double offset = kSpacingM * static_cast<double>(scene.targets.size());
  target.initial.p_C_T_m = scene.episode.r_star_m + Eigen::Vector3d(offset, 0, 0);
  return target;
}
}  // namespace

void add_library_target(SceneSpec& scene, const std::string& model) {
  TargetSpec target = placed_target(scene);
  target.model = model;
  scene.targets.push_back(target);
}

void add_mesh_target(SceneSpec& scene, const std::filesystem::path& mesh_path) {
  TargetSpec target = placed_target(scene);
  // Absolute, so the path means the same whichever folder the scene is later saved to.
  target.mesh_path = std::filesystem::absolute(mesh_path).lexically_normal().string();
  scene.targets.push_back(target);
}

void remove_target(SceneSpec& scene, int index) {
  if (index < 0 || index >= static_cast<int>(scene.targets.size())) return;
  scene.targets.erase(scene.targets.begin() + index);
}

void set_motion_preset(TargetSpec& target, MotionPreset preset) {
  target.motion = preset;
  // The tumble preset implies torque-free tumbling; the others leave the flag as it is.
  if (preset == MotionPreset::Tumble) target.tumble = true;
}

void set_seed(SceneSpec& scene, std::uint64_t seed) { scene.seed = seed; }

SceneSpec rebased_scene(const SceneSpec& scene, const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  SceneSpec copy = scene;
  const fs::path old_folder = fs::absolute(scene.source_file).parent_path();
  const fs::path new_folder = fs::absolute(file).parent_path();
  for (TargetSpec& t : copy.targets) {
    if (t.mesh_path.empty() || fs::path(t.mesh_path).is_absolute()) continue;
    t.mesh_path = fs::relative(old_folder / t.mesh_path, new_folder).string();
  }
  copy.source_file = file;
  return copy;
}

}  // namespace avt
