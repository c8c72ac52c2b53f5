#pragma once
// The agent that acts while the recurrent TD3 learns: the actor's action plus Gaussian noise
// of a set std, clipped to [-1, 1] (TD3's exploration). Like EpsilonGreedyAgent it reads the
// window from the FrameHistory the recorder keeps, so each frame is encoded once.
#include <Eigen/Core>
#include <random>

#include "agents/agent.h"
#include "agents/dqn/frame_history.h"
#include "agents/rtd3/rtd3_learner.h"

namespace avt {

class NoisyActorAgent : public Agent {
 public:
  NoisyActorAgent(const Rtd3Learner& learner, const FrameHistory& history, std::mt19937_64& rng)
      : learner_(learner), history_(history), rng_(rng) {}
  std::string name() const override { return "rtd3-training"; }
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;
  // Std of the exploration noise, in action units (the bound is 1).
  void set_noise(double std) { noise_std_ = std; }
  // The action flown at the last decision, in [-1, 1]^3: what the replay stores.
  const Eigen::Vector3f& last_action() const { return last_action_; }
  // Mean |a| of the actor's own (noise-free) actions this episode, for the log.
  double mean_action_norm() const { return decisions_ > 0 ? norm_sum_ / decisions_ : 0; }

 private:
  const Rtd3Learner& learner_;
  const FrameHistory& history_;
  std::mt19937_64& rng_;
  ChaserSpec chaser_;
  double noise_std_ = 0.3;
  Eigen::Vector3f last_action_ = Eigen::Vector3f::Zero();
  double norm_sum_ = 0;
  long decisions_ = 0;
};

}  // namespace avt
