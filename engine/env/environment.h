#pragma once
// The environment contract of paper §II: reset(seed), step(command) -> observation, reward,
// terminated, truncated, info. Built once from a SceneSpec (tier 2), it rebuilds the episode
// state (tier 3) on reset. Rendering follows physics; physics never renders.
#include <memory>
#include <random>

#include "engine/env/chaser_command.h"
#include "engine/env/observation.h"
#include "engine/env/perturbation.h"
#include "engine/env/reward.h"
#include "engine/physics/world.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene_spec.h"

namespace avt {

class Environment {
 public:
  // Loads meshes, computes inertia, uploads to the GPU. Throws InputError on bad targets.
  explicit Environment(const SceneSpec& scene);
  ~Environment();

  const StepResult& reset(std::uint64_t seed);
  const StepResult& step(const ChaserCommand& command);

  // Third-person view of chaser and targets for videos and the studio.
  const CameraImages& render_observer();
  // The same view from a caller-chosen observer pose O in I (OpenCV axes: x right, y down,
  // z forward), e.g. the studio's orbit camera. Uses observer_intrinsics().
  const CameraImages& render_observer(const Eigen::Isometry3d& T_I_O);

  const SceneSpec& scene() const { return scene_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Intrinsics& observer_intrinsics() const { return observer_intrinsics_; }
  const StepResult& last() const { return result_; }
  // The camera images before blur, for tests of the blur rule.
  const CameraImages& raw_camera() const { return camera_images_; }

  // Camera pose in I (C is axis-aligned with B, at the front face of the chaser).
  Eigen::Isometry3d T_I_C() const;

 private:
  struct Compiled;  // meshes, GPU handles, render targets
  // Renders, blurs and fills ground truth; the first frame of an episode seeds the blur.
  void observe(bool first_frame);

  SceneSpec scene_;
  Intrinsics intrinsics_;
  Intrinsics observer_intrinsics_;
  std::unique_ptr<Compiled> compiled_;
  std::unique_ptr<World> world_;
  std::mt19937_64 rng_;
  DelayedEnding ending_;
  FrameBlur rgb_blur_;
  FrameBlur depth_blur_;
  CameraImages camera_images_;
  CameraImages observer_images_;
  cv::Mat blurred_rgb_;       // CV_8UC3, observation buffer when blur is on
  cv::Mat blurred_depth_m_;   // CV_32FC1, m, observation buffer when blur is on
  StepResult result_;
  double last_noise_factor_ = 1;
  double last_delay_s_ = 0;
  bool last_collision_ = false;
};

}  // namespace avt
