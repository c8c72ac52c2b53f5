#pragma once
// Does nothing: action 0 every step. The baseline for "how long does the target stay".
#include "agents/agent.h"

namespace avt {

class IdleAgent : public Agent {
 public:
  std::string name() const override { return "idle"; }
  void reset(const AgentContext& context) override { chaser_ = context.chaser; }
  ChaserCommand act(const Observation& observation) override;

 private:
  ChaserSpec chaser_;
};

}  // namespace avt
