#include "engine/env/environment.h"

#include "engine/env/step.h"

namespace avt {

Environment::Environment(const SceneSpec& scene) : Environment(CompiledWorld::compile(scene)) {}

Environment::Environment(std::shared_ptr<const CompiledWorld> world) : world_(std::move(world)), scratch_(*world_) {}

Environment::~Environment() = default;

const StepResult& Environment::reset(std::uint64_t seed) { return reset_episode(*world_, state_, scratch_, seed); }

const StepResult& Environment::step(const ChaserCommand& command) { return avt::step(*world_, state_, scratch_, command); }

const StepResult& Environment::restore(const EpisodeState& state) {
  state_ = state;
  return observe(*world_, state_, scratch_);
}

const StepResult& Environment::place_target(std::size_t i, const Eigen::Vector3d& p_C_T_m,
                                            const Eigen::Quaterniond& q_C_T) {
  return avt::place_target(*world_, state_, scratch_, i, p_C_T_m, q_C_T);
}

void Environment::push_target(std::size_t i, const Eigen::Vector3d& force_I_N) {
  avt::push_target(*world_, state_, i, force_I_N);
}

const StepResult& Environment::change_sky(const SceneSpec& scene) {
  world_ = world_->with_sky(scene);
  return avt::change_sky(*world_, state_, scratch_);
}

void Environment::change_conditions(const SceneSpec& scene) { world_ = world_->with_conditions(scene); }

}  // namespace avt
