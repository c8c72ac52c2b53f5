#include "app/common/episode_runner.h"

#include "app/common/interrupt.h"

namespace avt {

EpisodeStats run_headless_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                                  const StepObserver& on_step) {
  return run_episode(env, agent, seed, max_steps, on_step, StopRequest(interrupted));
}

}  // namespace avt
