#pragma once
// Drives an agent in a real Environment the way run/eval do: ground truth goes only to an
// agent that asks for it (Agent::needs_ground_truth), right before act().
#include <cstdint>

#include "agents/agent.h"
#include "engine/env/environment.h"

namespace avt::testing {

// Runs up to `steps` steps from reset(seed); after each one calls visit(result), which may
// return false to stop; so does the episode's end. Returns the steps taken.
template <class Visit>
int run_agent(Environment& env, Agent& agent, std::uint64_t seed, int steps, Visit visit) {
  const StepResult* result = &env.reset(seed);
  agent.reset(make_agent_context(env.scene(), env.intrinsics(), seed));
  int taken = 0;
  while (taken < steps) {
    if (agent.needs_ground_truth()) agent.observe_ground_truth(result->info);
    result = &env.step(agent.act(result->observation));
    ++taken;
    if (!visit(*result) || result->terminated || result->truncated) break;
  }
  return taken;
}

}  // namespace avt::testing
