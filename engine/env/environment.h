#pragma once
// The environment contract of paper §II: reset(seed), step(command) -> observation, reward,
// terminated, truncated, info. Three tiers, as in MuJoCo's spec -> model -> data:
//   SceneSpec (the file) -> CompiledWorld (built once, shareable) -> EpisodeState (a value).
// An Environment owns one compiled world (shared), one episode state and one step scratch, and
// calls the step of engine/env/step.h on them; it adds nothing to it. The third-person view
// of videos and the studio is engine/env/observer_camera.h. This header pulls in no GL or
// Bullet header.
#include <memory>

#include "engine/env/chaser_command.h"
#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"
#include "engine/env/step_scratch.h"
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

  // Everything that changes; a copy is a snapshot (a few hundred bytes plus the frame and the
  // blur history).
  const EpisodeState& state() const { return state_; }
  // Continues from a snapshot of an environment on the same compiled world: the next steps
  // give the same bits as they did after the snapshot, while no contact was in progress when
  // it was taken (engine/physics/physics_world.h). Returns the observation and info of that
  // moment, without rendering.
  const StepResult& restore(const EpisodeState& state);
  // engine/env/step.h's place_target and push_target on this environment's state. A bad
  // index is an InputError.
  const StepResult& place_target(std::size_t i, const Eigen::Vector3d& p_C_T_m, const Eigen::Quaterniond& q_C_T);
  void push_target(std::size_t i, const Eigen::Vector3d& force_I_N);
  // engine/env/step.h's change_sky under CompiledWorld::with_sky(scene): this environment
  // then has a world of its own. Throws std::invalid_argument when `scene` changes more than
  // the sky (lighting, sensors, randomisation).
  const StepResult& change_sky(const SceneSpec& scene);
  // The next episode's conditions (sky and perturbations, CompiledWorld::with_conditions):
  // they take effect at the next reset(), which then gives the bits of a fresh Environment
  // of `scene`. Throws std::invalid_argument when `scene` changes anything else.
  void change_conditions(const SceneSpec& scene);

  // The compiled world (scene, intrinsics, constants); shared with other environments.
  const std::shared_ptr<const CompiledWorld>& world() const { return world_; }
  // The result of the last reset, step, restore or placement.
  const StepResult& last() const { return scratch_.result; }

 private:
  std::shared_ptr<const CompiledWorld> world_;
  StepScratch scratch_;
  EpisodeState state_;
};

}  // namespace avt
