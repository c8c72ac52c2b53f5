#pragma once
// The agents the studio offers, read from the registry's own list of specs, so a new agent
// (DQN when its checkpoint loader lands) appears without studio changes.
#include <string>
#include <vector>

namespace avt {

struct AgentChoice {
  std::string spec;      // "pbvs:kcf", or "dqn:" for a spec that takes an argument
  std::string label;     // shown in the agent panel
  std::string argument;  // placeholder of the spec's argument ("FILE", "PATH"), "" for none
};

// Parses agent_specs_help() ("idle, random, script:FILE, pbvs:kcf, ... oracle (note)").
std::vector<AgentChoice> agent_choices(const std::string& registry_help);

}  // namespace avt
