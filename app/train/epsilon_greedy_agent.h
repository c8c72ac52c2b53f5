#pragma once
// The agent that acts while it learns: epsilon-greedy on the learner's online network. It
// reads the state from the FrameHistory the ExperienceRecorder keeps (which has already
// taken the current frame when run_episode calls act), so each frame is encoded once.
#include <random>

#include "agents/agent.h"
#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/frame_history.h"

namespace avt {

class EpsilonGreedyAgent : public Agent {
 public:
  EpsilonGreedyAgent(const DqnLearner& learner, const FrameHistory& history, std::mt19937_64& rng)
      : learner_(learner), history_(history), rng_(rng) {}
  std::string name() const override { return "dqn-training"; }
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;

  void set_epsilon(double epsilon) { epsilon_ = epsilon; }
  // Mean over this episode's decisions of max_a Q(s, a) (paper Fig. 14b).
  double mean_max_q() const { return decisions_ > 0 ? max_q_sum_ / decisions_ : 0; }
  // The network's greedy action at the last decision (flown or not).
  int greedy() const { return greedy_; }

 private:
  const DqnLearner& learner_;
  const FrameHistory& history_;
  std::mt19937_64& rng_;
  ChaserSpec chaser_;
  double epsilon_ = 1;      // unitless, chance of a uniform random action
  double max_q_sum_ = 0;    // sum over decisions of max_a Q
  long decisions_ = 0;      // decisions this episode
  int greedy_ = -1;         // argmax_a Q at the last decision
};

}  // namespace avt
