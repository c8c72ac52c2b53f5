#include "engine/env/step.h"

#include "engine/env/environment.h"

namespace avt {

namespace {

// This thread's scratch: one environment, rebuilt when another world comes (holding the
// world's shared_ptr keeps it alive, so a cached pointer can never name a new world).
Environment& scratch_for(const std::shared_ptr<const CompiledWorld>& world) {
  thread_local std::unique_ptr<Environment> scratch;
  if (!scratch || scratch->compiled_world() != world) scratch = std::make_unique<Environment>(world);
  return *scratch;
}

}  // namespace

const StepResult& step(const std::shared_ptr<const CompiledWorld>& world, EpisodeState& state,
                       const ChaserCommand& command) {
  Environment& env = scratch_for(world);
  env.restore(state);
  const StepResult& result = env.step(command);
  state = env.snapshot();
  return result;
}

EpisodeState reset_state(const std::shared_ptr<const CompiledWorld>& world, std::uint64_t seed) {
  Environment& env = scratch_for(world);
  env.reset(seed);
  return env.snapshot();
}

}  // namespace avt
