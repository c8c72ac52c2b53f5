#pragma once
// Uniform over the 11 discrete actions (paper Table 2, rows 1-3), seeded per episode.
#include <random>

#include "agents/agent.h"

namespace avt {

class RandomAgent : public Agent {
 public:
  std::string name() const override { return "random"; }
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;

 private:
  ChaserSpec chaser_;
  std::mt19937_64 rng_;
};

}  // namespace avt
