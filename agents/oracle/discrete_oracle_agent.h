#pragma once
// `oracle:discrete`: the best one-step choice among the 11 discrete actions, made on the TRUE
// state. Each action's chaser displacement over one control period is predicted from the
// actuator model, the target's from its true velocity, and the action whose predicted next
// p_C_T lies closest to r* is taken. It is the upper bound of what a policy over this action
// set can do from one step of lookahead (the DQN's figure of merit divides by it), never a
// competitor: its name says so wherever it is shown.
//
// Failure policy: without this step's ground truth (a caller that skipped
// observe_ground_truth) act() asserts; there is no fallback to guessing.
#include <optional>

#include "agents/agent.h"
#include "engine/env/observation.h"

namespace avt {

class DiscreteOracleAgent : public Agent {
 public:
  std::string name() const override { return "oracle:discrete (upper bound)"; }
  void reset(const AgentContext& context) override;
  bool needs_ground_truth() const override { return true; }
  void observe_ground_truth(const StepInfo& info) override { truth_ = info; }
  ChaserCommand act(const Observation& observation) override;

  // m, the chaser's displacement in C over one period under `action`, moving at v_C_mps.
  Eigen::Vector3d chaser_displacement_C(int action, const Eigen::Vector3d& v_C_mps) const;

 private:
  AgentContext context_;
  std::optional<StepInfo> truth_;  // this step's ground truth
};

}  // namespace avt
