#pragma once
// Tier 2 of the environment (spec -> compiled world -> episode state), in the style of
// MuJoCo's mjModel: what is built once from a SceneSpec and never changes. Meshes, mass
// properties, intrinsics, and every number the step uses, computed once (StepConstants), so
// the step never reads the spec. Any number of environments share one; they must draw from
// one thread, since they share one GL context.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/env/perturbation.h"
#include "engine/env/reward.h"
#include "engine/orbit/orbit_sky.h"
#include "engine/physics/physics_world.h"
#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct GpuScene;  // the GL side, in engine/env/gpu_scene.h (engine-internal: it pulls in GL)

// The numbers one step needs, compiled from the scene.
struct StepConstants {
  ActuatorMode actuator = ActuatorMode::Force;
  double action_bound = 50;         // N, m/s or m: |u|inf bound of a command (one action unit)
  double control_period_s = 0.1;    // s, nominal period of one step
  double substep_s = 0.01;          // s, Bullet's fixed substep
  bool attitude_controlled = false; // chaser.attitude controlled: commands turn the chaser (turn_C_rad)
  PerturbationModel perturbations;  // actuator noise, delay and blur frame count
  SensorsSpec sensors;              // camera and depth models and their randomisation (plain numbers)
  RewardRule reward;                // r_vis - lambda * e, and r*
  EndingRule ending;                // delayed ending and truncation
  // The `lighting` block (a `randomisation.lighting` section alone implies the defaults);
  // absent: the paper's fixed sun and shader.
  std::optional<LightingSpec> lighting;
  std::optional<LightingRandomisationSpec> lighting_randomisation;
  // `lighting.from_orbit`: the sun, the Earth and the eclipse of the reference orbit, per frame.
  std::optional<OrbitSkyModel> orbit_sky;
};

// True when `a` and `b` describe the same compiled world apart from the sky (`lighting`,
// `sensors`, `randomisation`): what CompiledWorld::with_sky accepts.
bool differs_only_in_sky(const SceneSpec& a, const SceneSpec& b);
// The same, with `perturbations` allowed to differ too: what CompiledWorld::with_conditions
// accepts (an episode's conditions, as training draws them between episodes).
bool differs_only_in_conditions(const SceneSpec& a, const SceneSpec& b);

class CompiledWorld {
 public:
  // Loads meshes, computes inertia, uploads to the GPU. Throws InputError on bad targets.
  static std::shared_ptr<const CompiledWorld> compile(const SceneSpec& scene);
  // Everything compile() checks (every mesh, texture and mass property) without a GL context
  // or an upload: what `avt scene validate` needs. Throws InputError like compile(); returns
  // the warnings (a missing texture drawn in a flat colour).
  static std::vector<std::string> validate(const SceneSpec& scene);
  // The same world under another sky, for the studio's live edits: `scene` may differ from
  // scene() only in `lighting`, `sensors` and `randomisation` (anything else throws
  // std::invalid_argument). Shares the meshes, mass properties and GL context; nothing is
  // loaded again.
  std::shared_ptr<const CompiledWorld> with_sky(const SceneSpec& scene) const;
  // with_sky() that also takes other `perturbations` (actuator noise, delay, blur). Meant
  // between episodes: the blur history is sized at reset, so use it before one.
  std::shared_ptr<const CompiledWorld> with_conditions(const SceneSpec& scene) const;
  ~CompiledWorld();
  CompiledWorld(const CompiledWorld&) = delete;
  CompiledWorld& operator=(const CompiledWorld&) = delete;

  // The description it was compiled from: for reports, agents' fit checks and the initial
  // state's distributions at reset. The step itself reads constants() only.
  const SceneSpec& scene() const { return scene_; }
  const StepConstants& constants() const { return constants_; }
  const Intrinsics& intrinsics() const { return intrinsics_; }
  // What the camera renders: intrinsics() scaled by camera.supersample (the same at 1).
  const Intrinsics& render_intrinsics() const { return render_intrinsics_; }
  const Intrinsics& observer_intrinsics() const { return observer_intrinsics_; }
  const std::vector<TargetModel>& target_models() const { return target_models_; }
  std::size_t target_count() const { return target_models_.size(); }
  const std::vector<std::string>& warnings() const { return warnings_; }  // what loaded with a fallback
  const Eigen::Vector3d& p_B_C() const { return p_B_C_; }  // m, camera in the chaser body frame
  // Drawing changes GL state, never the world's contents: hence a mutable view from const.
  GpuScene& gpu() const { return *gpu_; }
  // Frames drawn in this world's GL context so far (every camera and observer): tests count
  // renders with it.
  std::uint64_t draw_count() const;
  // GL_RENDERER of the world's context: is it a GPU or llvmpipe (benches print it).
  std::string gl_renderer() const;

 private:
  CompiledWorld(const SceneSpec& scene, bool upload);
  CompiledWorld(const CompiledWorld& base, const SceneSpec& scene);  // with_sky(), with_conditions()
  // The chaser's box, the sun's shadow caster, once a lit scene with shadows needs it.
  void upload_chaser_box();

  SceneSpec scene_;
  StepConstants constants_;
  Intrinsics intrinsics_;
  Intrinsics render_intrinsics_;
  Intrinsics observer_intrinsics_;
  std::vector<TargetModel> target_models_;
  Eigen::Vector3d p_B_C_ = Eigen::Vector3d::Zero();
  std::vector<std::string> warnings_;
  std::shared_ptr<GpuScene> gpu_;  // shared by the worlds with_sky() makes
};

}  // namespace avt
