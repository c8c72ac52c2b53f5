#pragma once
// One episode for the headless commands (`avt run`, `avt eval`, training, the studies): the
// agents' one loop (agents/agent_loop.h), stopped by SIGINT/SIGTERM.
#include <cstdint>

#include "agents/agent_loop.h"

namespace avt {

// agents/agent_loop.h's run_episode with the process's interrupt as its stop request.
EpisodeStats run_headless_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                                  const StepObserver& on_step = {});

}  // namespace avt
