#include "agents/random/random_agent.h"

#include "engine/env/action_set.h"

namespace avt {

void RandomAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  rng_.seed(context.seed ^ 0x9E3779B97F4A7C15ULL);  // decorrelated from the environment's stream
}

ChaserCommand RandomAgent::act(const Observation&) {
  const int action = std::uniform_int_distribution<int>(0, kActionCount - 1)(rng_);
  return command_from_action(action, chaser_);
}

}  // namespace avt
