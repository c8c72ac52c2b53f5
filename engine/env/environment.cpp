#include "engine/env/environment.h"

#include <cassert>
#include <opencv2/imgproc.hpp>

#include "engine/env/action_set.h"
#include "engine/env/initial_state.h"
#include "engine/io/input_error.h"
#include "engine/io/mesh_loader.h"
#include "engine/io/target_library.h"
#include "engine/physics/mass_properties.h"

namespace avt {

namespace {

constexpr std::uint8_t kTrackedTargetId = 1;
constexpr std::uint8_t kChaserId = 200;
// The sun's travel direction in I: from behind the chaser's left shoulder.
const Eigen::Vector3d kSunDirection_I = Eigen::Vector3d(0.45, 0.35, 1.0).normalized();

CameraSpec observer_camera() {
  CameraSpec c;
  c.width_px = 384;
  c.height_px = 384;
  c.fov_x_deg = c.fov_y_deg = 55;
  c.near_m = 0.1;
  c.far_m = 200;
  return c;
}

// Finds the mesh a target asks for: a library model or a path relative to the scene file.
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
  return load_mesh(path, t.scale, field + ".mesh_path");
}

// Any failure to find or read the mesh is reported against the scene field that asked for it.
MeshData load_target_mesh(const SceneSpec& scene, std::size_t i) {
  const std::string field = "$.targets[" + std::to_string(i) + "]";
  try {
    return find_target_mesh(scene, i, field);
  } catch (const InputError& e) {
    if (e.file() == scene.source_file.string()) throw;
    throw InputError(scene.source_file.string(), field + (scene.targets[i].model.empty() ? ".mesh_path" : ".model"),
                     e.what());
  }
}

// Look-at pose of an OpenCV-convention camera (y down) at `eye` facing `focus`.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& focus) {
  const Eigen::Vector3d z = (focus - eye).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

Eigen::Isometry3d pose(const BodyState& s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = s.q_I_B.toRotationMatrix();
  T.translation() = s.p_I_m;
  return T;
}

}  // namespace

// Everything built once from the scene: GPU meshes, framebuffers and frame offsets.
struct Environment::Compiled {
  Renderer renderer;
  std::vector<const GpuMesh*> target_meshes;
  std::vector<Eigen::Isometry3d> T_T_M;  // mesh frame M in the target frame T (COM offset)
  const GpuMesh* chaser_mesh = nullptr;
  Eigen::Vector3d p_B_C;                 // m, camera position in the chaser body frame
  RenderTarget camera_target;
  RenderTarget observer_target;
  std::vector<DrawItem> draw_items;      // reused every frame: no per-frame allocation

  Compiled(const Intrinsics& camera, const Intrinsics& observer)
      : camera_target((renderer.context().make_current(), camera.width_px), camera.height_px),
        observer_target(observer.width_px, observer.height_px) {}
};

Environment::Environment(const SceneSpec& scene)
    : scene_(scene),
      intrinsics_(Intrinsics::from_camera(scene.camera)),
      observer_intrinsics_(Intrinsics::from_camera(observer_camera())),
      ending_(scene.episode),
      rgb_blur_(scene.perturbations.blur_level),
      depth_blur_(scene.perturbations.blur_level) {
  if (scene_.targets.empty()) throw InputError(scene.source_file.string(), "$.targets", "needs at least one target");
  compiled_ = std::make_unique<Compiled>(intrinsics_, observer_intrinsics_);
  std::vector<TargetModel> models;
  for (std::size_t i = 0; i < scene_.targets.size(); ++i) {
    const TargetSpec& t = scene_.targets[i];
    const MeshData mesh = load_target_mesh(scene_, i);
    TargetModel model;
    model.mass = compute_mass_properties(mesh, t.mass_kg);
    model.tumble = t.tumble || t.motion == MotionPreset::Tumble;
    for (const Eigen::Vector3f& p_M : mesh.positions)
      model.hull_points_T.push_back(p_M - model.mass.com_M.cast<float>());
    Eigen::Isometry3d T_T_M = Eigen::Isometry3d::Identity();
    T_T_M.translation() = -model.mass.com_M;
    compiled_->T_T_M.push_back(T_T_M);
    compiled_->target_meshes.push_back(&compiled_->renderer.upload(mesh));
    models.push_back(std::move(model));
  }
  const std::filesystem::path chaser_file = asset_dir() / "chaser" / "chaser.obj";
  if (std::filesystem::exists(chaser_file))
    compiled_->chaser_mesh = &compiled_->renderer.upload(load_mesh(chaser_file, 1.0));
  compiled_->p_B_C = Eigen::Vector3d(0, 0, scene_.chaser.size_m.z() / 2);
  world_ = std::make_unique<World>(scene_.chaser, std::move(models));
}

Environment::~Environment() = default;

Eigen::Isometry3d Environment::T_I_C() const {
  Eigen::Isometry3d T = pose(world_->chaser_state());
  T.translation() += T.linear() * compiled_->p_B_C;
  return T;
}

const StepResult& Environment::reset(std::uint64_t seed) {
  rng_.seed(seed);
  // The chaser starts at rest at the origin, B aligned with I.
  BodyState chaser;
  const Eigen::Isometry3d T_I_C0 = Eigen::Translation3d(compiled_->p_B_C) * Eigen::Isometry3d::Identity();
  std::vector<BodyState> targets;
  for (const TargetSpec& t : scene_.targets) {
    const TargetStart start = draw_target_start(t, scene_.episode, intrinsics_, rng_);
    BodyState s;
    s.p_I_m = T_I_C0 * start.p_C_T_m;
    s.v_I_mps = T_I_C0.linear() * start.v_C_T_mps;
    s.q_I_B = Eigen::Quaterniond(T_I_C0.linear()) * start.q_C_T;
    s.w_I_radps = s.q_I_B * start.w_T_radps;
    targets.push_back(s);
  }
  world_->reset(chaser, targets);
  ending_.reset();
  last_noise_factor_ = 1;
  last_delay_s_ = 0;
  last_collision_ = false;
  result_ = StepResult{};
  observe(true);
  return result_;
}

const StepResult& Environment::step(const ChaserCommand& command) {
  const ChaserSpec& c = scene_.chaser;
  const EpisodeSpec& e = scene_.episode;
  const PerturbationDraw draw = draw_perturbation(scene_.perturbations, rng_);
  // Saturate to the actuator's |u|inf bound, then apply the actuator's disturbance.
  const double bound = action_unit(c);
  const Eigen::Vector3d u_B = command.u_B.cwiseMax(-bound).cwiseMin(bound) * draw.noise_factor;
  Actuation actuation;
  actuation.mode = c.actuator;
  actuation.value_I = world_->chaser_state().q_I_B * u_B;
  if (c.actuator == ActuatorMode::Position) {
    actuation.value_I /= e.control_period_s;  // the servo covers the step in one nominal period
    actuation.active_s = e.control_period_s;
  }
  // A delayed step runs longer under the same (stale) command.
  const double duration = e.control_period_s + draw.delay_s;
  last_collision_ = world_->advance(actuation, duration, e.control_period_s / e.substeps);
  last_noise_factor_ = draw.noise_factor;
  last_delay_s_ = draw.delay_s;
  const int step = result_.observation.step + 1;
  const double time = result_.observation.time_s + duration;
  observe(false);
  result_.observation.step = step;
  result_.observation.time_s = time;
  result_.reward = step_reward(e, result_.info.in_view, result_.info.error_m);
  result_.terminated = ending_.update(result_.info.in_view, result_.info.error_m);
  result_.truncated = !result_.terminated && step >= e.max_steps;
  result_.info.lost_steps = ending_.lost_steps();
  return result_;
}

void Environment::observe(bool first_frame) {
  Compiled& k = *compiled_;
  const Eigen::Isometry3d T_C_I = T_I_C().inverse();
  StepInfo& info = result_.info;
  info.chaser = world_->chaser_state();
  info.targets.resize(world_->target_count());
  k.draw_items.clear();
  for (std::size_t i = 0; i < world_->target_count(); ++i) {
    info.targets[i] = world_->target_state(i);
    const Eigen::Isometry3d T_C_T = T_C_I * pose(info.targets[i]);
    k.draw_items.push_back({k.target_meshes[i], T_C_T * k.T_T_M[i], static_cast<std::uint8_t>(kTrackedTargetId + i)});
  }
  Lighting lighting;
  lighting.sun_direction_C = T_C_I.linear() * kSunDirection_I;
  k.renderer.draw(k.camera_target, intrinsics_, k.draw_items, lighting);
  k.camera_target.read_back(intrinsics_, camera_images_);

  // Blur is the mean of the last frames; at level 0 the observation aliases the render.
  Observation& obs = result_.observation;
  if (scene_.perturbations.blur_level == 0) {
    obs.rgb = camera_images_.rgb;
    obs.depth_m = camera_images_.depth_m;
  } else {
    if (first_frame) {
      rgb_blur_.reset(camera_images_.rgb);
      depth_blur_.reset(camera_images_.depth_m);
    }
    rgb_blur_.push(camera_images_.rgb, blurred_rgb_);
    depth_blur_.push(camera_images_.depth_m, blurred_depth_m_);
    obs.rgb = blurred_rgb_;
    obs.depth_m = blurred_depth_m_;
  }

  // Ground truth of the tracked (first) target.
  const Eigen::Isometry3d T_C_T = T_C_I * pose(info.targets[0]);
  info.p_C_T = T_C_T.translation();
  info.q_C_T = Eigen::Quaterniond(T_C_T.linear());
  info.in_view = intrinsics_.in_view(info.p_C_T);
  info.error_m = (info.p_C_T - scene_.episode.r_star_m).norm();
  info.collision = last_collision_;
  info.noise_factor = last_noise_factor_;
  info.delay_s = last_delay_s_;
  info.mask = camera_images_.mask;
  info.lost_steps = ending_.lost_steps();
  if (world_->target_count() == 1) {
    info.bbox = cv::boundingRect(camera_images_.mask);
  } else {
    cv::Mat tracked = camera_images_.mask == kTrackedTargetId;
    info.bbox = cv::boundingRect(tracked);
  }
}

const CameraImages& Environment::render_observer() {
  const BodyState chaser = world_->chaser_state();
  const BodyState& target = result_.info.targets.at(0);
  // Over the chaser's shoulder, far enough back to frame both bodies.
  const Eigen::Vector3d focus = (chaser.p_I_m + target.p_I_m) / 2;
  const double separation = (target.p_I_m - chaser.p_I_m).norm();
  const Eigen::Vector3d eye = chaser.p_I_m + Eigen::Vector3d(-0.55, -0.45, -0.7).normalized() * std::max(6.0, 0.9 * separation + 4.0);
  return render_observer(look_at(eye, focus));
}

const CameraImages& Environment::render_observer(const Eigen::Isometry3d& T_I_O) {
  Compiled& k = *compiled_;
  const BodyState chaser = world_->chaser_state();
  const Eigen::Isometry3d T_O_I = T_I_O.inverse();
  k.draw_items.clear();
  if (k.chaser_mesh) k.draw_items.push_back({k.chaser_mesh, T_O_I * pose(chaser), kChaserId});
  for (std::size_t i = 0; i < world_->target_count(); ++i)
    k.draw_items.push_back({k.target_meshes[i], T_O_I * pose(result_.info.targets[i]) * k.T_T_M[i],
                            static_cast<std::uint8_t>(kTrackedTargetId + i)});
  Lighting lighting;
  lighting.sun_direction_C = T_O_I.linear() * kSunDirection_I;
  k.renderer.draw(k.observer_target, observer_intrinsics_, k.draw_items, lighting);
  k.observer_target.read_back(observer_intrinsics_, observer_images_);
  return observer_images_;
}

}  // namespace avt
