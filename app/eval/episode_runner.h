#pragma once
// One episode of agent and environment, shared by `avt run`, `avt eval` and the studio's
// batch tools: the agent decides, the environment steps, and the two are timed apart.
#include <cstdint>
#include <functional>

#include "agents/agent.h"
#include "engine/env/environment.h"

namespace avt {

struct EpisodeStats {
  int length = 0;              // steps taken
  double episode_return = 0;   // sum of rewards
  bool terminated = false;     // lost for more than W steps
  bool truncated = false;      // reached max_steps
  bool interrupted = false;    // stopped by SIGINT/SIGTERM
  int collisions = 0;          // steps with chaser-target contact
  double agent_seconds = 0;    // s spent in Agent::act
  double env_seconds = 0;      // s spent in Environment::step

  double decisions_per_s() const { return agent_seconds > 0 ? length / agent_seconds : 0; }
  double env_steps_per_s() const { return env_seconds > 0 ? length / env_seconds : 0; }
};

// Called after reset (command == nullptr) and after every step with the command that led to it.
using StepObserver = std::function<void(const StepResult& result, const ChaserCommand* command)>;

// Runs until terminated, truncated, `max_steps` or an interrupt (when `stop_on_interrupt`).
EpisodeStats run_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                         const StepObserver& on_step = {});

}  // namespace avt
