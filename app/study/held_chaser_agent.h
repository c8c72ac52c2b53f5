#pragma once
// Wraps an agent so the chaser stays still (paper §V-B-3): the inner agent sees every
// observation (and, if it is the oracle, the ground truth) and decides as usual, its choice
// is recorded, but the environment is stepped with action 0.
#include <vector>

#include "agents/agent.h"

namespace avt {

class HeldChaserAgent : public Agent {
 public:
  explicit HeldChaserAgent(Agent& inner) : inner_(inner) {}
  std::string name() const override { return inner_.name(); }
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;
  const AgentTelemetry& telemetry() const override { return inner_.telemetry(); }
  bool needs_ground_truth() const override { return inner_.needs_ground_truth(); }
  void observe_ground_truth(const StepInfo& info) override { inner_.observe_ground_truth(info); }
  // The inner agent's, so a model held still is still checked against the scene it meets.
  AgentRequirements requirements() const override { return inner_.requirements(); }

  // The discrete action the inner agent chose at each step of the episode.
  const std::vector<int>& chosen() const { return chosen_; }

 private:
  Agent& inner_;
  ChaserSpec chaser_;
  std::vector<int> chosen_;
};

// The discrete action a command stands for: its own index, or for a continuous command
// (force, velocity) the action whose direction is closest to it (0 when it is ~zero).
int discrete_action_of(const ChaserCommand& command);

}  // namespace avt
