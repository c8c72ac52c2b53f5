#include "engine/env/environment.h"

#include <cassert>
#include <opencv2/imgproc.hpp>

#include "engine/image/cv_image.h"

#include "engine/env/action_set.h"
#include "engine/env/gpu_world.h"
#include "engine/physics/world.h"
#include "engine/render/renderer.h"
#include "engine/env/initial_state.h"

namespace avt {

namespace {

constexpr std::uint8_t kTrackedTargetId = 1;
constexpr std::uint8_t kChaserId = 200;
// The sun's travel direction in I: from behind the chaser's left shoulder.
const Eigen::Vector3d kSunDirection_I = Eigen::Vector3d(0.45, 0.35, 1.0).normalized();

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

// What one environment owns beside its state: the Bullet dynamics (rebuilt from the state on
// reset and restore) and its framebuffers in the compiled world's GL context.
struct Environment::Scratch {
  World world;
  RenderTarget camera_target;
  RenderTarget observer_target;
  std::vector<DrawItem> draw_items;  // reused every frame: no per-frame allocation

  explicit Scratch(const CompiledWorld& w)
      : world(w.scene().chaser, w.target_models()),
        camera_target((w.gpu().renderer.context().make_current(), w.intrinsics().width_px), w.intrinsics().height_px),
        observer_target(w.observer_intrinsics().width_px, w.observer_intrinsics().height_px) {}
};

PixelRect Environment::full_frame() const {
  return {0, 0, world_->intrinsics().width_px, world_->intrinsics().height_px};
}

Environment::Environment(const SceneSpec& scene) : Environment(CompiledWorld::compile(scene)) {}

Environment::Environment(std::shared_ptr<const CompiledWorld> world)
    : world_(std::move(world)), scratch_(std::make_unique<Scratch>(*world_)) {
  const SceneSpec& scene = world_->scene();
  state_.ending = DelayedEnding(scene.episode);
  state_.rgb_blur = FrameBlur<Image8u3>(scene.perturbations.blur_level);
  state_.depth_blur = FrameBlur<Image32f1>(scene.perturbations.blur_level);
}

Environment::~Environment() = default;

Eigen::Isometry3d Environment::T_I_C() const {
  Eigen::Isometry3d T = pose(scratch_->world.chaser_state());
  T.translation() += T.linear() * world_->p_B_C();
  return T;
}

void Environment::reset_physics(std::uint64_t seed) {
  const SceneSpec& scene = world_->scene();
  state_.rng.seed(seed);
  // The chaser starts at rest at the origin, B aligned with I.
  BodyState chaser;
  const Eigen::Isometry3d T_I_C0 = Eigen::Translation3d(world_->p_B_C()) * Eigen::Isometry3d::Identity();
  std::vector<BodyState> targets;
  for (const TargetSpec& t : scene.targets) {
    const TargetStart start = draw_target_start(t, scene.episode, world_->intrinsics(), state_.rng);
    BodyState s;
    s.p_I_m = T_I_C0 * start.p_C_T_m;
    s.v_I_mps = T_I_C0.linear() * start.v_C_T_mps;
    s.q_I_B = Eigen::Quaterniond(T_I_C0.linear()) * start.q_C_T;
    s.w_I_radps = s.q_I_B * start.w_T_radps;
    targets.push_back(s);
  }
  scratch_->world.reset(chaser, targets);
  state_.ending.reset();
  state_.step = 0;
  state_.time_s = 0;
  state_.last_command = ChaserCommand{};
  state_.noise_factor = 1;
  state_.delay_s = 0;
  state_.collision = false;
  state_.push_I_N.setZero();
  pending_push_I_N_.clear();
}

const StepResult& Environment::reset(std::uint64_t seed) {
  reset_physics(seed);
  render_camera();
  return finish_rendered_reset();
}

const StepResult& Environment::finish_rendered_reset() {
  blur_observation(true);
  fill_info();
  fill_outcome();
  return result_;
}

void Environment::step_physics(const ChaserCommand& command) {
  const SceneSpec& scene = world_->scene();
  const ChaserSpec& c = scene.chaser;
  const EpisodeSpec& e = scene.episode;
  const PerturbationDraw draw = draw_perturbation(scene.perturbations, state_.rng);
  // Saturate to the actuator's |u|inf bound, then apply the actuator's disturbance.
  const double bound = action_unit(c);
  const Eigen::Vector3d u_B = command.u_B.cwiseMax(-bound).cwiseMin(bound) * draw.noise_factor;
  World& world = scratch_->world;
  Actuation actuation;
  actuation.mode = c.actuator;
  actuation.value_I = world.chaser_state().q_I_B * u_B;
  if (c.actuator == ActuatorMode::Position) {
    actuation.value_I /= e.control_period_s;  // the servo covers the step in one nominal period
    actuation.active_s = e.control_period_s;
  }
  // A user's push lasts this one step.
  actuation.target_force_I_N = std::move(pending_push_I_N_);
  pending_push_I_N_.clear();
  state_.push_I_N = actuation.target_force_I_N.empty() ? Eigen::Vector3d::Zero() : actuation.target_force_I_N[0];
  // A delayed step runs longer under the same (stale) command.
  const double duration = e.control_period_s + draw.delay_s;
  state_.collision = world.advance(actuation, duration, e.control_period_s / e.substeps);
  state_.noise_factor = draw.noise_factor;
  state_.delay_s = draw.delay_s;
  state_.last_command = command;
  state_.step += 1;
  state_.time_s += duration;
}

void Environment::push_target(std::size_t i, const Eigen::Vector3d& force_I_N) {
  if (i >= scene().targets.size()) return;
  pending_push_I_N_.resize(scene().targets.size(), Eigen::Vector3d::Zero());
  pending_push_I_N_[i] = force_I_N;
}

const StepResult& Environment::step(const ChaserCommand& command) {
  step_physics(command);
  render_camera();
  return finish_rendered_step();
}

const StepResult& Environment::finish_rendered_step() {
  blur_observation(false);
  fill_info();
  state_.ending.update(result_.info.in_view, result_.info.error_m);
  fill_outcome();
  return result_;
}

// The converted images land in this environment's own continuous buffers, so the observation
// never aliases a batch's staging buffers.
const StepResult& Environment::finish_step() { return finish_step(scratch_->camera_target, full_frame()); }

const StepResult& Environment::finish_reset() { return finish_reset(scratch_->camera_target, full_frame()); }

const StepResult& Environment::finish_step(const RenderTarget& target, const PixelRect& tile_px) {
  target.convert(world_->intrinsics(), tile_px, camera_images_);
  return finish_rendered_step();
}

const StepResult& Environment::finish_reset(const RenderTarget& target, const PixelRect& tile_px) {
  target.convert(world_->intrinsics(), tile_px, camera_images_);
  return finish_rendered_reset();
}

EpisodeState Environment::snapshot() const {
  EpisodeState copy = state_;
  copy.physics = scratch_->world.state();
  return copy;
}

const StepResult& Environment::restore(const EpisodeState& state) {
  state_ = state;
  scratch_->world.restore(state.physics);
  render_camera();
  // The observation is the blur history's mean as it stood, not a new push.
  if (world_->scene().perturbations.blur_level > 0) {
    state_.rgb_blur.mean(blurred_rgb_);
    state_.depth_blur.mean(blurred_depth_m_);
  }
  blur_observation_views();
  fill_info();
  fill_outcome();
  return result_;
}

const StepResult& Environment::place_target(std::size_t i, const Eigen::Vector3d& p_C_T_m,
                                            const Eigen::Quaterniond& q_C_T) {
  World& world = scratch_->world;
  const Eigen::Isometry3d T_I_C_now = T_I_C();
  BodyState target = world.target_state(i);
  target.p_I_m = T_I_C_now * p_C_T_m;
  target.q_I_B = Eigen::Quaterniond(T_I_C_now.linear()) * q_C_T;
  world.set_target(i, target);
  render_camera();
  blur_observation(true);
  fill_info();
  fill_outcome();
  return result_;
}

void Environment::camera_view(std::vector<DrawItem>& items, Lighting& lighting) const {
  const GpuWorld& gpu = world_->gpu();
  const World& world = scratch_->world;
  const Eigen::Isometry3d T_C_I = T_I_C().inverse();
  items.clear();
  for (std::size_t i = 0; i < world.target_count(); ++i) {
    const Eigen::Isometry3d T_C_T = T_C_I * pose(world.target_state(i));
    items.push_back({gpu.target_meshes[i], T_C_T * gpu.T_T_M[i], static_cast<std::uint8_t>(kTrackedTargetId + i)});
  }
  lighting = Lighting{};
  lighting.sun_direction_C = T_C_I.linear() * kSunDirection_I;
}

void Environment::draw_camera() {
  Scratch& k = *scratch_;
  Lighting lighting;
  camera_view(k.draw_items, lighting);
  world_->gpu().renderer.draw(k.camera_target, world_->intrinsics(), k.draw_items, lighting);
  k.camera_target.read_pixels();
}

void Environment::render_camera() {
  draw_camera();
  scratch_->camera_target.convert(world_->intrinsics(), full_frame(), camera_images_);
}

void Environment::blur_observation(bool first_frame) {
  if (world_->scene().perturbations.blur_level > 0) {
    if (first_frame) {
      state_.rgb_blur.reset(camera_images_.rgb);
      state_.depth_blur.reset(camera_images_.depth_m);
    }
    state_.rgb_blur.push(camera_images_.rgb, blurred_rgb_);
    state_.depth_blur.push(camera_images_.depth_m, blurred_depth_m_);
  }
  blur_observation_views();
}

void Environment::blur_observation_views() {
  // At level 0 the observation aliases the render.
  Observation& obs = result_.observation;
  const bool blurred = world_->scene().perturbations.blur_level > 0;
  obs.rgb = blurred ? blurred_rgb_ : camera_images_.rgb;
  obs.depth_m = blurred ? blurred_depth_m_ : camera_images_.depth_m;
}

void Environment::fill_info() {
  const SceneSpec& scene = world_->scene();
  const World& world = scratch_->world;
  const Eigen::Isometry3d T_C_I = T_I_C().inverse();
  StepInfo& info = result_.info;
  info.chaser = world.chaser_state();
  info.targets.resize(world.target_count());
  for (std::size_t i = 0; i < world.target_count(); ++i) info.targets[i] = world.target_state(i);

  // Ground truth of the tracked (first) target.
  const Eigen::Isometry3d T_C_T = T_C_I * pose(info.targets[0]);
  info.p_C_T = T_C_T.translation();
  info.q_C_T = Eigen::Quaterniond(T_C_T.linear());
  info.in_view = world_->intrinsics().in_view(info.p_C_T);
  info.error_m = (info.p_C_T - scene.episode.r_star_m).norm();
  info.collision = state_.collision;
  info.noise_factor = state_.noise_factor;
  info.push_I_N = state_.push_I_N;
  info.delay_s = state_.delay_s;
  info.mask = camera_images_.mask;
  info.lost_steps = state_.ending.lost_steps();
  if (world.target_count() == 1) {
    info.bbox = from_cv(cv::boundingRect(cv_view(camera_images_.mask)));
  } else {
    cv::Mat tracked = cv_view(camera_images_.mask) == kTrackedTargetId;
    info.bbox = from_cv(cv::boundingRect(tracked));
  }
}

void Environment::fill_outcome() {
  const SceneSpec& scene = world_->scene();
  const StepInfo& info = result_.info;
  result_.info.lost_steps = state_.ending.lost_steps();
  // The outcome of the step that led here; a fresh episode has none.
  result_.observation.step = state_.step;
  result_.observation.time_s = state_.time_s;
  const bool stepped = state_.step > 0;
  result_.reward = stepped ? step_reward(scene.episode, info.in_view, info.error_m) : 0;
  result_.terminated = stepped && state_.ending.terminated();
  result_.truncated = stepped && !result_.terminated && state_.step >= scene.episode.max_steps;
}

const CameraImages& Environment::render_observer() {
  const BodyState chaser = scratch_->world.chaser_state();
  const BodyState& target = result_.info.targets.at(0);
  // Over the chaser's shoulder, far enough back to frame both bodies.
  const Eigen::Vector3d focus = (chaser.p_I_m + target.p_I_m) / 2;
  const double separation = (target.p_I_m - chaser.p_I_m).norm();
  const Eigen::Vector3d eye = chaser.p_I_m + Eigen::Vector3d(-0.55, -0.45, -0.7).normalized() * std::max(6.0, 0.9 * separation + 4.0);
  return render_observer(look_at(eye, focus));
}

const CameraImages& Environment::render_observer(const Eigen::Isometry3d& T_I_O) {
  Scratch& k = *scratch_;
  GpuWorld& gpu = world_->gpu();
  const BodyState chaser = k.world.chaser_state();
  const Eigen::Isometry3d T_O_I = T_I_O.inverse();
  k.draw_items.clear();
  if (gpu.chaser_mesh) k.draw_items.push_back({gpu.chaser_mesh, T_O_I * pose(chaser), kChaserId});
  for (std::size_t i = 0; i < k.world.target_count(); ++i)
    k.draw_items.push_back({gpu.target_meshes[i], T_O_I * pose(result_.info.targets[i]) * gpu.T_T_M[i],
                            static_cast<std::uint8_t>(kTrackedTargetId + i)});
  Lighting lighting;
  lighting.sun_direction_C = T_O_I.linear() * kSunDirection_I;
  gpu.renderer.draw(k.observer_target, world_->observer_intrinsics(), k.draw_items, lighting);
  k.observer_target.read_back(world_->observer_intrinsics(), observer_images_);
  return observer_images_;
}

}  // namespace avt
