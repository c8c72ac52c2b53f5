#include "app/eval/episode_runner.h"

#include <chrono>

#include "app/cli/interrupt.h"

namespace avt {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

EpisodeStats run_episode(Environment& env, Agent& agent, std::uint64_t seed, int max_steps,
                         const StepObserver& on_step) {
  EpisodeStats stats;
  const StepResult* result = &env.reset(seed);
  agent.reset(make_agent_context(env.scene(), env.intrinsics(), seed));
  if (on_step) on_step(*result, nullptr);
  while (stats.length < max_steps && !result->terminated && !result->truncated) {
    if (interrupted()) {
      stats.interrupted = true;
      break;
    }
    // Only an agent that declares itself an oracle is shown the ground truth.
    if (agent.needs_ground_truth()) agent.observe_ground_truth(result->info);
    auto t0 = Clock::now();
    const ChaserCommand command = agent.act(result->observation);
    stats.agent_seconds += seconds_since(t0);
    t0 = Clock::now();
    result = &env.step(command);
    stats.env_seconds += seconds_since(t0);
    ++stats.length;
    stats.episode_return += result->reward;
    stats.collisions += result->info.collision ? 1 : 0;
    if (on_step) on_step(*result, &command);
  }
  stats.terminated = result->terminated;
  stats.truncated = result->truncated;
  return stats;
}

}  // namespace avt
