#include "agents/agent_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/env/action_set.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

std::string number_text(double value, const char* unit) {
  std::ostringstream text;
  text << value << ' ' << unit;
  return text.str();
}

const char* action_scale_field(ActuatorMode mode) {
  switch (mode) {
    case ActuatorMode::Force: return "chaser.max_force_n";
    case ActuatorMode::Velocity: return "chaser.max_speed_mps";
    case ActuatorMode::Position: return "chaser.position_step_m";
  }
  return "chaser";
}

const char* action_scale_unit(ActuatorMode mode) {
  return mode == ActuatorMode::Force ? "N" : mode == ActuatorMode::Velocity ? "m/s" : "m";
}

// Exact for integers and for values read from the same decimal text; a tolerance would let
// 19.99 m pass for 20 m, which is still a different normalisation.
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// The scene's side of a message: its file, or its name for a scene built in memory.
std::string scene_name(const SceneSpec& scene) {
  return scene.source_file.empty() ? "scene \"" + scene.name + "\"" : scene.source_file.string();
}

// The agent's side of a message.
std::string agent_name(const AgentRequirements& r) { return r.declared_by.empty() ? "the agent" : r.declared_by; }

void add_if_differs(std::vector<SpecMismatch>& found, const char* field, double have, double need, const char* unit) {
  if (!same(have, need)) found.push_back({field, number_text(have, unit), number_text(need, unit)});
}

}  // namespace

std::vector<SpecMismatch> spec_mismatches(const AgentRequirements& r, const SceneSpec& scene) {
  std::vector<SpecMismatch> found;
  if (r.actuator && *r.actuator != scene.chaser.actuator)
    found.push_back({"chaser.actuator", std::string("\"") + to_string(scene.chaser.actuator) + "\"",
                     std::string("\"") + to_string(*r.actuator) + "\""});
  // The bound is compared in the actuator the agent was built for, when both agree on it.
  const ActuatorMode mode = r.actuator.value_or(scene.chaser.actuator);
  if (r.action_scale && mode == scene.chaser.actuator)
    add_if_differs(found, action_scale_field(mode), action_unit(scene.chaser), *r.action_scale,
                   action_scale_unit(mode));
  if (r.camera) {
    const CameraSpec& have = scene.camera;
    const CameraSpec& need = *r.camera;
    // The rendered size is what must agree: 64 px at supersample 4 gives the frames a network
    // trained on 256 px renders resized to 64 px reads, bit for bit (engine/render/supersample.h).
    const auto rendered = [](const CameraSpec& c) {
      return std::to_string(c.width_px * c.supersample) + "x" + std::to_string(c.height_px * c.supersample) + " px" +
             (c.supersample > 1 ? " rendered" : "");
    };
    if (have.width_px * have.supersample != need.width_px * need.supersample ||
        have.height_px * have.supersample != need.height_px * need.supersample)
      found.push_back({"camera.width_px/height_px", rendered(have), rendered(need)});
    add_if_differs(found, "camera.fov_x_deg", have.fov_x_deg, need.fov_x_deg, "deg");
    add_if_differs(found, "camera.fov_y_deg", have.fov_y_deg, need.fov_y_deg, "deg");
  }
  const std::optional<double> far_m = r.camera ? std::optional<double>(r.camera->far_m) : r.depth_far_m;
  if (far_m) add_if_differs(found, "camera.far_m", scene.camera.far_m, *far_m, "m");
  return found;
}

std::string describe(const SpecMismatch& m, const AgentRequirements& r, const SceneSpec& scene) {
  return scene_name(scene) + " " + m.field + " is " + m.scene + ", " + agent_name(r) + " needs " + m.required;
}

void require_agent_fits(const Agent& agent, const SceneSpec& scene) {
  if (agent.spec_mismatch_accepted()) return;
  const AgentRequirements required = agent.requirements();
  const std::vector<SpecMismatch> found = spec_mismatches(required, scene);
  if (found.empty()) return;
  std::string message = "is " + found.front().scene + ", but " + agent_name(required) + " needs " +
                        found.front().required;
  for (std::size_t i = 1; i < found.size(); ++i)
    message += "; " + found[i].field + " is " + found[i].scene + ", needs " + found[i].required;
  message += " (--allow-mismatch runs it anyway)";
  throw InputError(scene_name(scene), found.front().field, message);
}

std::vector<std::string> accept_and_log_mismatches(Agent& agent, const SceneSpec& scene) {
  agent.accept_spec_mismatch();
  const AgentRequirements required = agent.requirements();
  std::vector<std::string> lines;
  for (const SpecMismatch& m : spec_mismatches(required, scene)) {
    lines.push_back(describe(m, required, scene));
    std::fprintf(stderr, "warning: --allow-mismatch: %s\n", lines.back().c_str());
  }
  return lines;
}

std::vector<std::string> check_agent_fits(Agent& agent, const SceneSpec& scene, bool allow_mismatch) {
  if (allow_mismatch) return accept_and_log_mismatches(agent, scene);
  require_agent_fits(agent, scene);
  return {};
}

}  // namespace avt
