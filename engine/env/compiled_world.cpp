#include "engine/env/compiled_world.h"

#include "engine/env/action_set.h"
#include "engine/env/chaser_box.h"
#include "engine/env/gpu_scene.h"
#include "engine/io/input_error.h"
#include "engine/io/isolated_mesh_import.h"
#include "engine/io/mesh_loader.h"
#include "engine/io/target_library.h"
#include "engine/physics/mass_properties.h"
#include "engine/scene/scene_json.h"

#include <stdexcept>

namespace avt {

namespace {

// The third-person camera of videos and the studio: wide enough to frame chaser and target.
CameraSpec observer_camera() {
  CameraSpec c;
  c.width_px = 384;
  c.height_px = 384;
  c.fov_x_deg = c.fov_y_deg = 55;
  c.near_m = 0.1;
  c.far_m = 200;
  return c;
}

// Finds the mesh a target asks for: a library model (ours, loaded in process) or a user's file
// relative to the scene, imported in a child process under the scene's limits.
MeshData find_target_mesh(const SceneSpec& scene, std::size_t i, const std::string& field) {
  const TargetSpec& t = scene.targets[i];
  if (!t.model.empty()) {
    const TargetLibrary& library = TargetLibrary::shipped();
    const LibraryEntry* entry = library.find(t.model);
    if (!entry)
      throw InputError(scene.source_file.string(), field + ".model",
                       "unknown model \"" + t.model + "\" (library: " + library.names() + ")");
    return load_mesh(entry->file, t.scale, field + ".model");
  }
  std::filesystem::path path = t.mesh_path;
  if (path.is_relative()) path = scene.source_file.parent_path() / path;
  return import_mesh_isolated(path, t.scale, field + ".mesh_path", scene.mesh_import.with_environment());
}

// Any failure to find or read the mesh is reported against the scene field that asked for it.
MeshData load_target_mesh(const SceneSpec& scene, std::size_t i) {
  const std::string field = "$.targets[" + std::to_string(i) + "]";
  try {
    return find_target_mesh(scene, i, field);
  } catch (const InputError& e) {
    if (e.file() == scene.source_file.string()) throw;
    throw InputError(scene.source_file.string(), field + (scene.targets[i].model.empty() ? ".mesh_path" : ".model"),
                     e.file() + (e.field().empty() || e.field().rfind("$.", 0) == 0 ? "" : ": " + e.field()) + ": " +
                         e.reason());
  }
}

// The step's numbers, once: the action unit, the substep and the rules.
StepConstants compile_constants(const SceneSpec& scene) {
  const EpisodeSpec& e = scene.episode;
  StepConstants k;
  k.actuator = scene.chaser.actuator;
  k.action_bound = action_unit(scene.chaser);
  k.control_period_s = e.control_period_s;
  k.substep_s = e.control_period_s / e.substeps;
  k.attitude_controlled = scene.chaser.attitude == AttitudeMode::Controlled;
  k.perturbations = PerturbationModel::from(scene.perturbations);
  k.sensors = scene.sensors;
  k.reward = RewardRule::from(e);
  k.ending = EndingRule::from(e);
  k.lighting = scene.lighting;
  k.lighting_randomisation = scene.randomisation.lighting;
  if (k.lighting_randomisation && !k.lighting) k.lighting.emplace();
  // The sky follows the orbit only when the block asks (the scene's rules require an orbit model).
  if (k.lighting && k.lighting->from_orbit && scene.orbit.model != OrbitModel::Free)
    k.orbit_sky = orbit_sky_model(scene.orbit, k.lighting->eclipse.model);
  return k;
}

}  // namespace

std::shared_ptr<const CompiledWorld> CompiledWorld::compile(const SceneSpec& scene) {
  return std::shared_ptr<const CompiledWorld>(new CompiledWorld(scene, true));
}

std::vector<std::string> CompiledWorld::validate(const SceneSpec& scene) { return CompiledWorld(scene, false).warnings_; }

CompiledWorld::CompiledWorld(const SceneSpec& scene, bool upload)
    : scene_(scene),
      constants_(compile_constants(scene)),
      intrinsics_(Intrinsics::from_camera(scene.camera)),
      render_intrinsics_(intrinsics_.scaled(scene.camera.supersample)),
      observer_intrinsics_(Intrinsics::from_camera(observer_camera())) {
  if (scene_.targets.empty()) throw InputError(scene.source_file.string(), "$.targets", "needs at least one target");
  if (upload) gpu_ = std::make_shared<GpuScene>();
  for (std::size_t i = 0; i < scene_.targets.size(); ++i) {
    const TargetSpec& t = scene_.targets[i];
    const MeshData mesh = load_target_mesh(scene_, i);
    warnings_.insert(warnings_.end(), mesh.warnings.begin(), mesh.warnings.end());
    TargetModel model;
    model.mass = compute_mass_properties(mesh, t.mass_kg);
    model.tumble = t.tumble || t.motion == MotionPreset::Tumble;
    for (const Eigen::Vector3f& p_M : mesh.positions)
      model.hull_points_T.push_back(p_M - model.mass.com_M.cast<float>());
    Eigen::Isometry3d T_T_M = Eigen::Isometry3d::Identity();
    T_T_M.translation() = -model.mass.com_M;
    if (gpu_) {
      gpu_->T_T_M.push_back(T_T_M);
      gpu_->target_meshes.push_back(&gpu_->renderer.upload(mesh));
    }
    target_models_.push_back(std::move(model));
  }
  const std::filesystem::path chaser_file = asset_dir() / "chaser" / "chaser.obj";
  if (gpu_ && std::filesystem::exists(chaser_file))
    gpu_->chaser_mesh = &gpu_->renderer.upload(load_mesh(chaser_file, 1.0));
  p_B_C_ = Eigen::Vector3d(0, 0, scene_.chaser.size_m.z() / 2);
  upload_chaser_box();
}

namespace {
// The scene without the parts with_sky() (and, with `perturbations`, with_conditions()) may
// change, as JSON: equal means the same world.
std::string world_part(SceneSpec scene, bool perturbations) {
  scene.lighting.reset();
  scene.sensors = SensorsSpec{};
  scene.randomisation = RandomisationSpec{};
  if (perturbations) scene.perturbations = PerturbationSpec{};
  return scene_to_json(scene).dump();
}

bool same_world(const SceneSpec& a, const SceneSpec& b, bool perturbations) {
  // Relative mesh paths mean the same files only from the same folder.
  return a.source_file.parent_path() == b.source_file.parent_path() &&
         world_part(a, perturbations) == world_part(b, perturbations);
}
}  // namespace

bool differs_only_in_sky(const SceneSpec& a, const SceneSpec& b) { return same_world(a, b, false); }

bool differs_only_in_conditions(const SceneSpec& a, const SceneSpec& b) { return same_world(a, b, true); }

std::shared_ptr<const CompiledWorld> CompiledWorld::with_sky(const SceneSpec& scene) const {
  if (!differs_only_in_sky(scene, scene_))
    throw std::invalid_argument("with_sky: the scene differs in more than lighting, sensors and randomisation");
  return std::shared_ptr<const CompiledWorld>(new CompiledWorld(*this, scene));
}

std::shared_ptr<const CompiledWorld> CompiledWorld::with_conditions(const SceneSpec& scene) const {
  if (!differs_only_in_conditions(scene, scene_))
    throw std::invalid_argument(
        "with_conditions: the scene differs in more than lighting, sensors, randomisation and perturbations");
  return std::shared_ptr<const CompiledWorld>(new CompiledWorld(*this, scene));
}

CompiledWorld::CompiledWorld(const CompiledWorld& base, const SceneSpec& scene)
    : scene_(scene),
      constants_(compile_constants(scene)),
      intrinsics_(base.intrinsics_),
      render_intrinsics_(base.render_intrinsics_),
      observer_intrinsics_(base.observer_intrinsics_),
      target_models_(base.target_models_),
      p_B_C_(base.p_B_C_),
      warnings_(base.warnings_),
      gpu_(base.gpu_) {
  upload_chaser_box();
}

void CompiledWorld::upload_chaser_box() {
  // The chaser's box casts the sun's shadow (only a lit scene with shadows uploads it).
  if (gpu_ && !gpu_->chaser_box && constants_.lighting && constants_.lighting->shadows)
    gpu_->chaser_box = &gpu_->renderer.upload(box_mesh(scene_.chaser.size_m));
}

CompiledWorld::~CompiledWorld() = default;

std::uint64_t CompiledWorld::draw_count() const { return gpu_ ? gpu_->renderer.draw_count() : 0; }

std::string CompiledWorld::gl_renderer() const { return gpu_ ? gpu_->renderer.context().renderer() : ""; }

}  // namespace avt
