#include "agents/agent.h"

namespace avt {

AgentContext make_agent_context(const SceneSpec& scene, const Intrinsics& intrinsics, std::uint64_t seed) {
  AgentContext context;
  context.intrinsics = intrinsics;
  context.chaser = scene.chaser;
  context.r_star_m = scene.episode.r_star_m;
  context.control_period_s = scene.episode.control_period_s;
  context.seed = seed;
  return context;
}

}  // namespace avt
