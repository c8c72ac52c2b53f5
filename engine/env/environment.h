#pragma once
// The environment contract of paper §II: reset(seed), step(command) -> observation, reward,
// terminated, truncated, info. Three tiers, as in MuJoCo's spec -> model -> data:
//   SceneSpec (the file) -> CompiledWorld (built once, shareable) -> EpisodeState (a value).
// An Environment steps one EpisodeState on one CompiledWorld (engine/env/step.h has the same
// step as a free function of the two). Rendering follows physics;
// physics never renders. This header pulls in no GL or Bullet header.
#include <memory>

#include "engine/env/chaser_command.h"
#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"
#include "engine/render/camera_images.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene_spec.h"

namespace avt {

class Environment {
 public:
  // Compiles a world of its own. Throws InputError on bad targets.
  explicit Environment(const SceneSpec& scene);
  // Shares a compiled world with other environments (rendering on one thread: one GL context).
  explicit Environment(std::shared_ptr<const CompiledWorld> world);
  ~Environment();

  const StepResult& reset(std::uint64_t seed);
  const StepResult& step(const ChaserCommand& command);

  // A copy of everything that changes (a snapshot). Cheap: a few hundred bytes plus the
  // blur history when blur is on.
  EpisodeState snapshot() const;
  // Continues from a snapshot of an environment on the same compiled world: the next steps
  // give the same bits as they did after the snapshot, while no contact was in progress when
  // it was taken (engine/physics/world.h). Returns the observation and info of that moment.
  const StepResult& restore(const EpisodeState& state);
  // Sets target i directly: at p_C_T (m) with attitude q_C_T in the current camera frame,
  // keeping its velocities in I. The blur history restarts from the new frame; the step
  // count, ending count and generator go on. For studies that place targets on a grid.
  const StepResult& place_target(std::size_t i, const Eigen::Vector3d& p_C_T_m, const Eigen::Quaterniond& q_C_T);

  // Pushes target i with `force_I_N` (N in I, through its centre of mass) during the next
  // step only, as a user's hand would (the studio's Ctrl+drag). The step's info reports the
  // push on the tracked target; a later step without a new push has none.
  void push_target(std::size_t i, const Eigen::Vector3d& force_I_N);

  // The same step split in three for vector environments: step_physics (or reset_physics) on
  // any thread; then the camera on the GL context's thread; then finish_step (finish_reset)
  // on any thread. Together they are exactly step() (reset()). The camera is either
  //   - this environment's own: draw_camera(), then finish_step() / finish_reset(); or
  //   - a tile of a batch (engine/env/vector_env.h), which draws the cameras of many
  //     environments into one target with one read-back: camera_view() drawn by the caller
  //     and read back, then finish_step(target, tile) / finish_reset(target, tile).
  void step_physics(const ChaserCommand& command);
  void reset_physics(std::uint64_t seed);
  void draw_camera();
  const StepResult& finish_step();
  const StepResult& finish_reset();
  // What the camera sees now: the draw list (meshes of the compiled world) and its lighting.
  void camera_view(std::vector<DrawItem>& items, Lighting& lighting) const;
  const StepResult& finish_step(const RenderTarget& target, const PixelRect& tile_px);
  const StepResult& finish_reset(const RenderTarget& target, const PixelRect& tile_px);

  // Third-person view of chaser and targets for videos and the studio.
  const CameraImages& render_observer();
  // The same view from a caller-chosen observer pose O in I (OpenCV axes: x right, y down,
  // z forward), e.g. the studio's orbit camera. Uses observer_intrinsics().
  const CameraImages& render_observer(const Eigen::Isometry3d& T_I_O);

  const SceneSpec& scene() const { return world_->scene(); }
  const Intrinsics& intrinsics() const { return world_->intrinsics(); }
  const Intrinsics& observer_intrinsics() const { return world_->observer_intrinsics(); }
  const std::shared_ptr<const CompiledWorld>& compiled_world() const { return world_; }
  const StepResult& last() const { return result_; }
  // The camera images before blur, for tests of the blur rule.
  const CameraImages& raw_camera() const { return camera_images_; }

  // Camera pose in I (C is axis-aligned with B, at the front face of the chaser).
  Eigen::Isometry3d T_I_C() const;

 private:
  struct Scratch;  // this environment's Bullet dynamics and render targets, rebuilt from state
  void render_camera();  // draw_camera() and its conversion into camera_images_
  PixelRect full_frame() const;  // px, the whole camera image
  const StepResult& finish_rendered_step();   // once camera_images_ hold this step's frame
  const StepResult& finish_rendered_reset();
  // Blur is the mean of the last frames; the first frame of an episode seeds the history.
  void blur_observation(bool first_frame);
  void blur_observation_views();  // points the observation at the blurred or raw images
  // Ground truth of the current moment, from the physics and the render.
  void fill_info();
  // Reward, terminated and truncated of the step that led here, from the state.
  void fill_outcome();

  std::shared_ptr<const CompiledWorld> world_;
  std::unique_ptr<Scratch> scratch_;
  EpisodeState state_;            // all but the physics, which lives in scratch_ until a snapshot
  CameraImages camera_images_;
  CameraImages observer_images_;
  Image8u3 blurred_rgb_;          // observation buffer when blur is on
  Image32f1 blurred_depth_m_;     // m, observation buffer when blur is on
  StepResult result_;
  std::vector<Eigen::Vector3d> pending_push_I_N_;  // N in I per target, for the next step only
};

}  // namespace avt
