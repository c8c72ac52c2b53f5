#pragma once
// The scene a model file was trained in, stored in its header as "trained_for" and checked
// when the model meets a scene (agents/agent_fit.h). No LibTorch here.
#include <nlohmann/json.hpp>
#include <string>

#include "agents/agent.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// What `scene` gives an agent: its actuator and bound, and its camera.
AgentRequirements requirements_of(const SceneSpec& scene);

// {"actuator": "position", "action_scale": 0.5, "camera": {width_px, height_px, fov_x_deg,
// fov_y_deg, far_m}}: the header's "trained_for".
nlohmann::json to_json(const AgentRequirements& requirements);

// From a model or checkpoint header. A file written before "trained_for" gives what it can:
// the actuator named in its recorded command ("--actuator X"), and the network's depth divisor.
// Throws InputError naming `file` and the field when "trained_for" is malformed.
AgentRequirements requirements_from_header(const nlohmann::json& header, const std::string& file);

}  // namespace avt
