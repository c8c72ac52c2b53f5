#include "agents/agent_loop.h"

#include <chrono>

#include "agents/agent_fit.h"
#include "engine/orbit/propellant.h"

namespace avt {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

const StepResult& begin_episode(Environment& env, Agent& agent, std::uint64_t seed) {
  // Checked here, where every driver starts an episode, so no driver can forget it.
  require_agent_fits(agent, env.world()->scene());
  const StepResult& result = env.reset(seed);
  agent.reset(make_agent_context(env.world()->scene(), env.world()->intrinsics(), seed));
  return result;
}

ChaserCommand decide(Agent& agent, const StepResult& current) {
  // Only an agent that declares itself an oracle is shown the ground truth (agents/agent.h).
  if (agent.needs_ground_truth()) agent.observe_ground_truth(current.info);
  return agent.act(current.observation);
}

EpisodeStats run_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                         const StepObserver& on_step, const StopRequest& stop_requested) {
  EpisodeStats stats;
  const StepResult* result = &begin_episode(env, agent, seed);
  if (on_step) on_step(*result, nullptr);
  while (stats.length < max_steps && !result->terminated && !result->truncated) {
    if (stop_requested && stop_requested()) {
      stats.interrupted = true;
      break;
    }
    // Timed apart, so benchmarks and reports can tell the agent's cost from the simulator's.
    auto t0 = Clock::now();
    const ChaserCommand command = decide(agent, *result);
    stats.agent_seconds += seconds_since(t0);
    t0 = Clock::now();
    result = &env.step(command);
    stats.env_seconds += seconds_since(t0);
    ++stats.length;
    stats.episode_return += result->reward;
    stats.collisions += result->info.collision ? 1 : 0;
    stats.pointing_error_deg += result->info.pointing_error_deg;
    if (on_step) on_step(*result, &command);
  }
  if (stats.length > 0) stats.pointing_error_deg /= stats.length;
  stats.terminated = result->terminated;
  stats.truncated = result->truncated;
  const ChaserSpec& chaser = env.world()->scene().chaser;
  stats.delta_v_mps = result->info.delta_v_mps;
  stats.propellant_kg = propellant_kg(chaser.mass_kg, stats.delta_v_mps, chaser.isp_s);
  return stats;
}

}  // namespace avt
