#include "app/train/noisy_actor_agent.h"

#include <algorithm>

#include "engine/env/action_set.h"

namespace avt {

void NoisyActorAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  norm_sum_ = 0;
  decisions_ = 0;
  last_action_.setZero();
}

ChaserCommand NoisyActorAgent::act(const Observation&) {
  const std::vector<float> a = learner_.actions(history_.state().data(), 1, last_action_.data());
  // std::normal_distribution needs a positive std: a zero one flies the actor as it is.
  std::normal_distribution<double> noise(0.0, std::max(noise_std_, 1e-12));
  Eigen::Vector3d flown;
  for (int i = 0; i < 3; ++i) {
    const double n = noise_std_ > 0 ? noise(rng_) : 0.0;
    flown[i] = std::clamp(a[static_cast<std::size_t>(i)] + n, -1.0, 1.0);
  }
  norm_sum_ += Eigen::Vector3f(a[0], a[1], a[2]).norm();
  ++decisions_;
  last_action_ = flown.cast<float>();
  return command_from_continuous(flown, chaser_);
}

}  // namespace avt
