#pragma once
// The third-person view of chaser and targets, for videos and the studio. It only looks: it
// draws the bodies of a step's info under the episode's sky (the scene's `lighting`, with its
// shadows and the Earth, else the paper's sun) and changes no state.
#include <Eigen/Geometry>
#include <memory>

#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"
#include "engine/render/camera_images.h"

namespace avt {

class ObserverCamera {
 public:
  explicit ObserverCamera(std::shared_ptr<const CompiledWorld> world);  // makes its GL context current
  ~ObserverCamera();

  // Over the chaser's shoulder, far enough back to frame both bodies of `info`; `episode` is
  // the state `info` came from (its sky and time).
  const CameraImages& render(const StepInfo& info, const EpisodeState& episode);
  // From a caller-chosen observer pose O in I (OpenCV axes: x right, y down, z forward), such
  // as the studio's orbit camera, with the world's observer_intrinsics().
  const CameraImages& render(const StepInfo& info, const EpisodeState& episode, const Eigen::Isometry3d& T_I_O);

 private:
  struct Gl;  // its framebuffer and draw list
  std::shared_ptr<const CompiledWorld> world_;
  std::unique_ptr<Gl> gl_;
  CameraImages images_;
};

}  // namespace avt
