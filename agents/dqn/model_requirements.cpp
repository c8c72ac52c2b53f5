#include "agents/dqn/model_requirements.h"

#include <regex>

#include "engine/env/action_set.h"
#include "engine/io/input_error.h"
#include "engine/scene/enum_names.h"

namespace avt {

AgentRequirements requirements_of(const SceneSpec& scene) {
  AgentRequirements r;
  r.actuator = scene.chaser.actuator;
  r.action_scale = action_unit(scene.chaser);
  r.camera = scene.camera;
  return r;
}

nlohmann::json to_json(const AgentRequirements& r) {
  nlohmann::json json = nlohmann::json::object();
  if (r.actuator) json["actuator"] = to_string(*r.actuator);
  if (r.action_scale) json["action_scale"] = *r.action_scale;
  if (r.camera)
    json["camera"] = {{"width_px", r.camera->width_px}, {"height_px", r.camera->height_px},
                      {"fov_x_deg", r.camera->fov_x_deg}, {"fov_y_deg", r.camera->fov_y_deg},
                      {"far_m", r.camera->far_m}};
  // Written only when set, so a model trained without it keeps its bytes.
  if (r.camera && r.camera->supersample != 1) json["camera"]["supersample"] = r.camera->supersample;
  return json;
}

AgentRequirements requirements_from_header(const nlohmann::json& header, const std::string& file) {
  AgentRequirements r;
  r.declared_by = "model " + file;
  if (header.contains("network") && header["network"].contains("depth_far_m"))
    r.depth_far_m = header["network"]["depth_far_m"].get<double>();
  if (!header.contains("trained_for")) {
    // Older files: the training command is the only record of the actuator.
    const nlohmann::json* info = header.contains("info")    ? &header["info"]
                                 : header.contains("state") ? &header["state"]
                                                            : nullptr;
    std::smatch match;
    const std::string command = info && info->contains("command") ? (*info)["command"].get<std::string>() : "";
    static const std::regex actuator_flag("--actuator (\\w+)");
    if (std::regex_search(command, match, actuator_flag))
      r.actuator = parse_actuator(match[1].str(), file, "info.command --actuator");
    return r;
  }
  const nlohmann::json& t = header["trained_for"];
  try {
    if (t.contains("actuator"))
      r.actuator = parse_actuator(t.at("actuator").get<std::string>(), file, "trained_for.actuator");
    if (t.contains("action_scale")) r.action_scale = t.at("action_scale").get<double>();
    if (t.contains("camera")) {
      const nlohmann::json& c = t.at("camera");
      CameraSpec camera;
      camera.width_px = c.at("width_px").get<int>();
      camera.height_px = c.at("height_px").get<int>();
      camera.fov_x_deg = c.at("fov_x_deg").get<double>();
      camera.fov_y_deg = c.at("fov_y_deg").get<double>();
      camera.far_m = c.at("far_m").get<double>();
      camera.supersample = c.value("supersample", 1);
      r.camera = camera;
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "trained_for", std::string("malformed: ") + e.what());
  }
  return r;
}

}  // namespace avt
