#include "engine/env/step.h"

#include <atomic>
#include <opencv2/imgproc.hpp>

#include "engine/env/gpu_scene.h"
#include "engine/env/view_constants.h"
#include "engine/env/episode_seeds.h"
#include "engine/env/initial_state.h"
#include "engine/env/pointing_law.h"
#include "engine/image/cv_image.h"
#include "engine/io/input_error.h"
#include "engine/render/renderer.h"
#include "engine/render/supersample.h"

namespace avt {

namespace {



// Every moment gets a value no other moment of any state has had, so equal values mean the
// scratch's Bullet world holds exactly that state's physics.
std::uint64_t new_moment() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// Rebuilds the scratch's Bullet world from the state when it holds another moment (a
// snapshot restored, or another environment's state): no render.
void sync_physics(const EpisodeState& state, StepScratch& scratch) {
  if (scratch.synced_moment == state.moment) return;
  scratch.physics.restore(state.physics);
  scratch.synced_moment = state.moment;
}

// After Bullet moved: the state takes its bodies and becomes a new moment.
void record_physics(EpisodeState& state, StepScratch& scratch) {
  scratch.physics.read_state(state.physics);
  state.moment = new_moment();
  scratch.synced_moment = state.moment;
}

// A tile of the camera's render as the observed images: averaged down when supersampled.
void convert_camera_tile(const CompiledWorld& world, StepScratch& scratch, const RenderTarget& target,
                         const PixelRect& tile_px, CameraImages& out) {
  const int factor = world.scene().camera.supersample;
  if (factor <= 1) {
    target.convert(world.intrinsics(), tile_px, out);
    return;
  }
  target.convert(world.render_intrinsics(), tile_px, scratch.supersampled);
  average_down(scratch.supersampled, factor, out);
}

const PixelRect full_frame(const CompiledWorld& world) {
  return {0, 0, world.render_intrinsics().width_px, world.render_intrinsics().height_px};
}

// Blur is the mean of the last frames; the first frame of an episode seeds the history.
void blur_frame(const StepConstants& k, EpisodeState& state, bool first_frame) {
  if (k.perturbations.blur_frames <= 1) return;
  CameraFrame& f = state.frame;
  if (first_frame) {
    state.rgb_blur.reset(f.raw.rgb);
    state.depth_blur.reset(f.raw.depth_m);
  }
  state.rgb_blur.push(f.raw.rgb, f.blurred_rgb);
  state.depth_blur.push(f.raw.depth_m, f.blurred_depth_m);
}

// The images that reach the sensors: the render, or its blur (the exposure's integration).
const Image8u3& exposed_rgb(const StepConstants& k, const EpisodeState& state) {
  return k.perturbations.blur_frames > 1 ? state.frame.blurred_rgb : state.frame.raw.rgb;
}
const Image32f1& exposed_depth_m(const StepConstants& k, const EpisodeState& state) {
  return k.perturbations.blur_frames > 1 ? state.frame.blurred_depth_m : state.frame.raw.depth_m;
}

// The sensor models read out the exposed images, drawing from the state's sensor stream only.
// A first frame (reset, placement) has no time since the last one: auto-exposure holds.
void read_out_sensors(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, bool first_frame) {
  const StepConstants& k = world.constants();
  if (k.sensors.camera.enabled) {
    const double dt_s = first_frame ? 0.0 : k.control_period_s + state.delay_s;
    apply_camera_model(k.sensors.camera, state.sensors, dt_s, exposed_rgb(k, state), state.frame.sensed_rgb,
                       scratch.camera_model);
  }
  if (k.sensors.depth.enabled)
    apply_depth_model(k.sensors.depth, state.sensors, world.intrinsics(), exposed_rgb(k, state),
                      exposed_depth_m(k, state), state.frame.sensed_depth_m, scratch.depth_model);
}

// Without blur or sensor models the observation is the render itself.
void point_observation(const StepConstants& k, const EpisodeState& state, Observation& obs) {
  obs.rgb = k.sensors.camera.enabled ? state.frame.sensed_rgb : exposed_rgb(k, state);
  obs.depth_m = k.sensors.depth.enabled ? state.frame.sensed_depth_m : exposed_depth_m(k, state);
}

// Ground truth of the current moment, from the (synced) physics and the state's frame.
void fill_info(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch) {
  const PhysicsWorld& physics = scratch.physics;
  StepInfo& info = scratch.result.info;
  info.chaser = physics.chaser_state();
  info.targets.resize(physics.target_count());
  for (std::size_t i = 0; i < physics.target_count(); ++i) info.targets[i] = physics.target_state(i);

  // The tracked (first) target.
  const Eigen::Isometry3d T_C_T = camera_pose_I(world, info.chaser).inverse() * info.targets[0].T_I_body();
  info.p_C_T_m = T_C_T.translation();
  info.q_C_T = Eigen::Quaterniond(T_C_T.linear());
  info.in_view = world.intrinsics().in_view(info.p_C_T_m);
  info.error_m = (info.p_C_T_m - world.constants().reward.r_star_m).norm();
  info.pointing_error_deg = pointing_error_deg(info.p_C_T_m);
  info.collision = state.collision;
  info.delta_v_mps = state.delta_v_mps;
  info.noise_factor = state.noise_factor;
  info.push_I_N = state.push_I_N;
  info.delay_s = state.delay_s;
  info.mask = state.frame.raw.mask;
  if (physics.target_count() == 1) {
    info.bbox = from_cv(cv::boundingRect(cv_view(info.mask)));
  } else {
    cv::Mat tracked = cv_view(info.mask) == kTrackedTargetId;
    info.bbox = from_cv(cv::boundingRect(tracked));
  }
}

// Reward, terminated and truncated of the step that led here; a fresh episode has none.
void fill_outcome(const StepConstants& k, const EpisodeState& state, StepResult& r) {
  r.info.lost_steps = state.lost_steps;
  r.observation.step = state.step;
  r.observation.time_s = state.time_s;
  const bool stepped = state.step > 0;
  r.reward = stepped ? k.reward(r.info.in_view, r.info.error_m, state.step_delta_v_mps) : 0;
  r.terminated = stepped && k.ending.terminated(state.lost_steps);
  r.truncated = stepped && !r.terminated && state.step >= k.ending.max_steps;
}

// The episode's sun and Earth (scenes with a `lighting` block), from the line of sight at reset.
void draw_sky(const CompiledWorld& world, EpisodeState& state) {
  const StepConstants& k = world.constants();
  if (!k.lighting) return;
  state.lighting = draw_episode_lighting(*k.lighting, k.lighting_randomisation ? &*k.lighting_randomisation : nullptr,
                                         camera_start_I(world), state.p_I_target0_m, state.seed);
  // An orbit's sky: the episode's sun is the orbit's at t = 0 (each frame turns it on).
  if (k.orbit_sky) state.lighting.sun_direction_I = orbit_sky(*k.orbit_sky, state.physics.orbit, 0).sun_direction_I;
}

void check_target_index(const CompiledWorld& world, std::size_t i, const char* what) {
  if (i >= world.target_count())
    throw InputError(world.scene().source_file.string(), what,
                     "target index " + std::to_string(i) + " is out of range (the scene has " +
                         std::to_string(world.target_count()) + " targets)");
}

}  // namespace

Eigen::Isometry3d camera_start_I(const CompiledWorld& world) {
  return Eigen::Translation3d(world.p_B_C()) * Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d camera_pose_I(const CompiledWorld& world, const BodyState& chaser) {
  Eigen::Isometry3d T = chaser.T_I_body();
  T.translation() += T.linear() * world.p_B_C();
  return T;
}

void reset_physics(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::uint64_t seed) {
  const SceneSpec& scene = world.scene();
  state.rng.seed(seed);
  reset_sensor_state(world.constants().sensors, sensor_seed(seed), state.sensors);
  // The chaser starts at rest at the origin, B aligned with I.
  BodyState chaser;
  const Eigen::Isometry3d T_I_C0 = camera_start_I(world);
  std::vector<BodyState> targets;
  for (const TargetSpec& t : scene.targets) {
    const TargetStart start = draw_target_start(t, scene.episode, scene.orbit, world.p_B_C(), world.intrinsics(), state.rng);
    BodyState s;
    s.p_I_m = T_I_C0 * start.p_C_T_m;
    s.v_I_mps = T_I_C0.linear() * start.v_C_T_mps;
    s.q_I_body = Eigen::Quaterniond(T_I_C0.linear()) * start.q_C_T;
    s.w_I_radps = s.q_I_body * start.w_T_radps;
    targets.push_back(s);
  }
  scratch.physics.reset(chaser, targets);
  record_physics(state, scratch);
  // The episode's sky, from the start's line of sight (its own generator: no draw above moves).
  state.seed = seed;
  state.p_I_target0_m = targets[0].p_I_m;
  draw_sky(world, state);
  const int blur_level = world.constants().perturbations.blur_frames - 1;
  state.rgb_blur = FrameBlur<Image8u3>(blur_level);
  state.depth_blur = FrameBlur<Image32f1>(blur_level);
  state.lost_steps = 0;
  state.step = 0;
  state.time_s = 0;
  state.last_command = ChaserCommand{};
  state.noise_factor = 1;
  state.delay_s = 0;
  state.collision = false;
  state.delta_v_mps = 0;
  state.step_delta_v_mps = 0;
  state.push_I_N.setZero();
  state.pending_push_I_N.clear();
}

void step_physics(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, const ChaserCommand& command) {
  const StepConstants& k = world.constants();
  sync_physics(state, scratch);
  const PerturbationDraw draw = draw_perturbation(k.perturbations, state.rng);
  // Saturate to the actuator's |u|inf bound, then apply the actuator's disturbance.
  const Eigen::Vector3d u_B = command.u_B.cwiseMax(-k.action_bound).cwiseMin(k.action_bound) * draw.noise_factor;
  PhysicsWorld& physics = scratch.physics;
  Actuation actuation;
  actuation.mode = k.actuator;
  actuation.value_I = physics.chaser_state().q_I_body * u_B;
  if (k.actuator == ActuatorMode::Position) {
    actuation.value_I /= k.control_period_s;  // the servo covers the step in one nominal period
    actuation.active_s = k.control_period_s;
  }
  // The wheels turn C (B's axes) by the command's rotation from where it is now.
  if (k.attitude_controlled) {
    const Eigen::Vector3d& turn_C = command.turn_C_rad;
    const double angle_rad = turn_C.norm();
    const Eigen::Quaterniond q_C_target =
        angle_rad > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, turn_C / angle_rad)) : Eigen::Quaterniond::Identity();
    actuation.q_I_B_target = (physics.chaser_state().q_I_body * q_C_target).normalized();
  }
  // A user's push lasts this one step.
  actuation.target_force_I_N = std::move(state.pending_push_I_N);
  state.pending_push_I_N.clear();
  state.push_I_N = actuation.target_force_I_N.empty() ? Eigen::Vector3d::Zero() : actuation.target_force_I_N[0];
  // A delayed step runs longer under the same (stale) command.
  const double duration = k.control_period_s + draw.delay_s;
  const AdvanceResult advanced = physics.advance(actuation, duration, k.substep_s);
  state.collision = advanced.contact;
  state.delta_v_mps += advanced.delta_v_mps;
  state.step_delta_v_mps = advanced.delta_v_mps;
  record_physics(state, scratch);
  state.noise_factor = draw.noise_factor;
  state.delay_s = draw.delay_s;
  state.last_command = command;
  state.step += 1;
  state.time_s += duration;
}

void camera_view(const CompiledWorld& world, const EpisodeState& state, const StepScratch& scratch,
                 std::vector<DrawItem>& items, Lighting& lighting) {
  const GpuScene& gpu = world.gpu();
  const PhysicsWorld& physics = scratch.physics;
  const Eigen::Isometry3d T_C_I = camera_pose_I(world, physics.chaser_state()).inverse();
  items.clear();
  for (std::size_t i = 0; i < physics.target_count(); ++i) {
    const Eigen::Isometry3d T_C_T = T_C_I * physics.target_state(i).T_I_body();
    items.push_back({gpu.target_meshes[i], T_C_T * gpu.T_T_M[i], static_cast<std::uint8_t>(kTrackedTargetId + i)});
  }
  const std::optional<LightingSpec>& sky = world.constants().lighting;
  if (!sky) {
    lighting = Lighting{};
    lighting.sun_direction_C = T_C_I.linear() * sun_direction_I();
    return;
  }
  if (const auto& sky_model = world.constants().orbit_sky) {
    const OrbitSky orbit = orbit_sky(*sky_model, state.physics.orbit, state.time_s);
    lighting = frame_lighting(*sky, state.lighting, T_C_I.linear(), state.time_s, &orbit);
  } else {
    lighting = frame_lighting(*sky, state.lighting, T_C_I.linear(), state.time_s);
  }
  // The chaser's box: centred on B, and C sits at p_B_C with B's axes.
  if (gpu.chaser_box != nullptr)
    lighting.shadow_caster = {gpu.chaser_box, Eigen::Isometry3d(Eigen::Translation3d(-world.p_B_C())), 0};
}

void draw_camera_frame(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch) {
  Lighting lighting;
  camera_view(world, state, scratch, scratch.draw_items, lighting);
  world.gpu().renderer.draw(scratch.camera_target, world.render_intrinsics(), scratch.draw_items, lighting);
}

void draw_camera(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch) {
  draw_camera_frame(world, state, scratch);
  scratch.camera_target.read_pixels();
}

const StepResult& finish_frame(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch,
                               const RenderTarget& target, const PixelRect& tile_px, bool first_frame) {
  const StepConstants& k = world.constants();
  // The converted images land in the state's own buffers, never a batch's staging buffers.
  convert_camera_tile(world, scratch, target, tile_px, state.frame.raw);
  blur_frame(k, state, first_frame);
  read_out_sensors(world, state, scratch, first_frame);
  StepResult& r = scratch.result;
  point_observation(k, state, r.observation);
  fill_info(world, state, scratch);
  // A first frame (reset, placement) ends no step, so the lost count stands.
  if (!first_frame) state.lost_steps = k.ending.next_lost_steps(state.lost_steps, r.info.in_view, r.info.error_m);
  fill_outcome(k, state, r);
  return r;
}

const StepResult& finish_frame(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, bool first_frame) {
  return finish_frame(world, state, scratch, scratch.camera_target, full_frame(world), first_frame);
}

const StepResult& reset_episode(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::uint64_t seed) {
  reset_physics(world, state, scratch, seed);
  draw_camera(world, state, scratch);
  return finish_frame(world, state, scratch, true);
}

const StepResult& step(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, const ChaserCommand& command) {
  step_physics(world, state, scratch, command);
  draw_camera(world, state, scratch);
  return finish_frame(world, state, scratch, false);
}

const StepResult& observe(const CompiledWorld& world, const EpisodeState& state, StepScratch& scratch) {
  sync_physics(state, scratch);
  StepResult& r = scratch.result;
  point_observation(world.constants(), state, r.observation);
  fill_info(world, state, scratch);
  fill_outcome(world.constants(), state, r);
  return r;
}

const StepResult& place_target(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch, std::size_t i,
                               const Eigen::Vector3d& p_C_T_m, const Eigen::Quaterniond& q_C_T) {
  check_target_index(world, i, "target index");
  sync_physics(state, scratch);
  PhysicsWorld& physics = scratch.physics;
  const Eigen::Isometry3d T_I_C = camera_pose_I(world, physics.chaser_state());
  BodyState target = physics.target_state(i);
  target.p_I_m = T_I_C * p_C_T_m;
  target.q_I_body = Eigen::Quaterniond(T_I_C.linear()) * q_C_T;
  physics.set_target(i, target);
  record_physics(state, scratch);
  draw_camera(world, state, scratch);
  return finish_frame(world, state, scratch, true);
}

const StepResult& change_sky(const CompiledWorld& world, EpisodeState& state, StepScratch& scratch) {
  sync_physics(state, scratch);
  // As a reset with this seed would draw them; the sensors' stream restarts with their values.
  draw_sky(world, state);
  reset_sensor_state(world.constants().sensors, sensor_seed(state.seed), state.sensors);
  draw_camera(world, state, scratch);
  return finish_frame(world, state, scratch, true);
}

void push_target(const CompiledWorld& world, EpisodeState& state, std::size_t i, const Eigen::Vector3d& force_I_N) {
  check_target_index(world, i, "target index");
  state.pending_push_I_N.resize(world.target_count(), Eigen::Vector3d::Zero());
  state.pending_push_I_N[i] = force_I_N;
}

}  // namespace avt
