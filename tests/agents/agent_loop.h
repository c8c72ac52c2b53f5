#pragma once
// The agents' one loop (agents/agent_loop.h) with a per-step visitor that can stop it, so
// tests drive agents exactly as run/eval do, ground-truth gate included.
#include <cstdint>

#include "agents/agent_loop.h"

namespace avt::testing {

// Runs up to `steps` steps from reset(seed); after each one calls visit(result), which may
// return false to stop; so does the episode's end. Returns the steps taken.
template <class Visit>
int run_agent(Environment& env, Agent& agent, std::uint64_t seed, int steps, Visit visit) {
  bool stop = false;
  const EpisodeStats stats = run_episode(
      env, agent, seed, steps, [&](const StepResult& result, const ChaserCommand* command) {
        if (command && !visit(result)) stop = true;
      },
      [&] { return stop; });
  return stats.length;
}

}  // namespace avt::testing
