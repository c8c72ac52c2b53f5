#pragma once
// Replays a scripted list of {from_step, action} entries for headless runs.
// File: {"actions": [{"from_step": 0, "action": 5}, {"from_step": 30, "action": 0}]}
// An entry may give a continuous action instead, "u": [ax, ay, az] in [-1, 1]^3, which scales
// the actuator's bound per axis (docs/scene-format.md, "Action spaces").
#include <filesystem>
#include <optional>
#include <vector>

#include "agents/agent.h"

namespace avt {

struct ScriptEntry {
  int from_step = 0;  // steps, first step the action applies to
  int action = 0;     // discrete action 0..10
  std::optional<Eigen::Vector3d> u;  // unitless in [-1, 1]^3: a continuous action instead
};

class ScriptAgent : public Agent {
 public:
  // Throws InputError naming the file and field on a bad script.
  explicit ScriptAgent(const std::filesystem::path& file);
  std::string name() const override { return "script"; }
  void reset(const AgentContext& context) override { chaser_ = context.chaser; }
  ChaserCommand act(const Observation& observation) override;
  const std::vector<ScriptEntry>& entries() const { return entries_; }

 private:
  std::vector<ScriptEntry> entries_;  // sorted by from_step
  ChaserSpec chaser_;
};

}  // namespace avt
