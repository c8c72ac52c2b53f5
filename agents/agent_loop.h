#pragma once
// The one agent loop (DESIGN.md §Agents): reset both sides, then decide and step until the
// episode ends. It is also the one place the ground-truth gate lives: StepInfo reaches an
// agent only when it declares itself an oracle (Agent::needs_ground_truth), right before
// act(). Every driver (eval, run, training, the studio, the studies, the tests) goes
// through begin_episode/decide or run_episode, so no other code hands StepInfo to an agent.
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
  bool interrupted = false;    // stopped by the caller's stop request (SIGINT/SIGTERM, a test)
  int collisions = 0;          // steps with chaser-target contact
  double delta_v_mps = 0;      // m/s, the chaser's delta-v spent (StepInfo::delta_v_mps at the end)
  double propellant_kg = 0;    // kg, what that delta-v burns (rocket equation, the scene's chaser.isp_s)
  double pointing_error_deg = 0;  // deg, mean over the steps of StepInfo::pointing_error_deg (0 without steps)
  double agent_seconds = 0;    // s spent in Agent::act
  double env_seconds = 0;      // s spent in Environment::step

  double decisions_per_s() const { return agent_seconds > 0 ? length / agent_seconds : 0; }
  double env_steps_per_s() const { return env_seconds > 0 ? length / env_seconds : 0; }
};

// Resets the environment with `seed`, then the agent with the context its scene implies.
// Throws InputError when the agent does not fit the scene (agents/agent_fit.h).
const StepResult& begin_episode(Environment& env, Agent& agent, std::uint64_t seed);

// The agent's command for the current step `current`: the gate, then act().
ChaserCommand decide(Agent& agent, const StepResult& current);

// Called after reset (command == nullptr) and after every step with the command that led to it.
using StepObserver = std::function<void(const StepResult& result, const ChaserCommand* command)>;
// Asked before every decision; true ends the episode early as interrupted.
using StopRequest = std::function<bool()>;

// Runs until terminated, truncated, `max_steps` or a stop request.
EpisodeStats run_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                         const StepObserver& on_step = {}, const StopRequest& stop_requested = {});

}  // namespace avt
