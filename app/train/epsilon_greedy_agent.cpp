#include "app/train/epsilon_greedy_agent.h"

#include <algorithm>

#include "agents/dqn/q_model.h"
#include "engine/env/action_set.h"

namespace avt {

void EpsilonGreedyAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  max_q_sum_ = 0;
  decisions_ = 0;
}

ChaserCommand EpsilonGreedyAgent::act(const Observation&) {
  // Q of the current state every step, so the logged action values cover the whole episode.
  const std::vector<float> q = learner_.q_values(history_.state().data());
  telemetry_.q_values.assign(q.begin(), q.end());
  max_q_sum_ += *std::max_element(q.begin(), q.end());
  ++decisions_;
  greedy_ = greedy_action(q.data(), kActionCount);
  const bool explore = std::uniform_real_distribution<double>(0, 1)(rng_) < epsilon_;
  const int action = explore ? std::uniform_int_distribution<int>(0, kActionCount - 1)(rng_) : greedy_;
  return command_from_action(action, chaser_);
}

}  // namespace avt
