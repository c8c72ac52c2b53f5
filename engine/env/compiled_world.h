#pragma once
// Tier 2 of the environment (spec -> compiled world -> episode state), in the style of
// MuJoCo's mjModel: what is built once from a SceneSpec and never changes. Meshes, mass
// properties, intrinsics, the action set's actuator and the GPU buffers. Any number of
// environments share one; they must draw from one thread, since they share one GL context.
#include <memory>
#include <string>
#include <vector>

#include "engine/physics/world.h"
#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct GpuWorld;  // the GL side, in engine/env/gpu_world.h (engine-internal: it pulls in GL)

class CompiledWorld {
 public:
  // Loads meshes, computes inertia, uploads to the GPU. Throws InputError on bad targets.
  static std::shared_ptr<const CompiledWorld> compile(const SceneSpec& scene);
  // Everything compile() checks (every mesh, texture and mass property) without a GL context
  // or an upload: what `avt scene validate` needs. Throws InputError like compile(); returns
  // the warnings (a missing texture drawn in a flat colour).
  static std::vector<std::string> validate(const SceneSpec& scene);
  ~CompiledWorld();
  CompiledWorld(const CompiledWorld&) = delete;
  CompiledWorld& operator=(const CompiledWorld&) = delete;

  const SceneSpec& scene() const { return scene_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  const Intrinsics& observer_intrinsics() const { return observer_intrinsics_; }
  const std::vector<TargetModel>& target_models() const { return target_models_; }
  const std::vector<std::string>& warnings() const { return warnings_; }  // what loaded with a fallback
  const Eigen::Vector3d& p_B_C() const { return p_B_C_; }  // m, camera in the chaser body frame
  // Drawing changes GL state, never the world's contents: hence a mutable view from const.
  GpuWorld& gpu() const { return *gpu_; }

 private:
  CompiledWorld(const SceneSpec& scene, bool upload);

  SceneSpec scene_;
  Intrinsics intrinsics_;
  Intrinsics observer_intrinsics_;
  std::vector<TargetModel> target_models_;
  Eigen::Vector3d p_B_C_ = Eigen::Vector3d::Zero();
  std::vector<std::string> warnings_;
  std::unique_ptr<GpuWorld> gpu_;
};

}  // namespace avt
