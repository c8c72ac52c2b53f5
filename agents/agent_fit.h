#pragma once
// Where an agent meets a scene: what the agent declares it needs (Agent::requirements) against
// what the scene gives. A model trained for position steps must not silently fly a force
// chaser, nor a network normalised to a 20 m far clip read a 50 m one.
#include <string>
#include <vector>

#include "agents/agent.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct SpecMismatch {
  std::string field;     // the scene's field: "chaser.actuator", "camera.far_m", ...
  std::string scene;     // what the scene has, as text
  std::string required;  // what the agent needs, as text
};

// Every difference, in a fixed order (actuator, its bound, camera, depth divisor).
std::vector<SpecMismatch> spec_mismatches(const AgentRequirements& required, const SceneSpec& scene);

// One line naming both sides: `scene.json chaser.actuator is "force", model m.avtdqn needs "position"`.
std::string describe(const SpecMismatch& mismatch, const AgentRequirements& required, const SceneSpec& scene);

// Throws InputError (exit code 2) naming the scene's file and field and the agent's side when
// the agent does not fit, unless it accepted the mismatch (Agent::accept_spec_mismatch).
void require_agent_fits(const Agent& agent, const SceneSpec& scene);

// For --allow-mismatch: marks the agent and prints each difference to stderr once, as a
// warning. Returns the lines printed (for summaries).
std::vector<std::string> accept_and_log_mismatches(Agent& agent, const SceneSpec& scene);

// What a driver calls before any work: accept_and_log_mismatches when `allow_mismatch`, else
// require_agent_fits (and no lines).
std::vector<std::string> check_agent_fits(Agent& agent, const SceneSpec& scene, bool allow_mismatch);

}  // namespace avt
