#include "agents/rtd3/actor_spec.h"

#include <nlohmann/json.hpp>

#include "engine/io/input_error.h"

namespace avt {

NetworkSpec ActorSpec::frame_spec() const {
  NetworkSpec spec;
  spec.input = QInput::Rgbd;
  spec.history = window;
  spec.resolution_px = resolution_px;
  spec.depth_far_m = depth_far_m;
  return spec;
}

bool is_actor_resolution(int resolution_px) {
  return resolution_px >= 32 && resolution_px <= 256 && resolution_px % 16 == 0;
}

nlohmann::json to_json(const ActorSpec& s) {
  return {{"window", s.window}, {"resolution_px", s.resolution_px}, {"depth_far_m", s.depth_far_m},
          {"action_size", s.action_size}, {"previous_action", s.previous_action}};
}

ActorSpec actor_spec_from_json(const nlohmann::json& j, const std::string& file) {
  ActorSpec s;
  try {
    s.window = j.at("window").get<int>();
    s.resolution_px = j.at("resolution_px").get<int>();
    s.depth_far_m = j.at("depth_far_m").get<double>();
    s.action_size = j.at("action_size").get<int>();
    s.previous_action = j.value("previous_action", false);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "actor", std::string("is malformed: ") + e.what());
  }
  if (s.window < 1 || s.window > 16) throw InputError(file, "actor.window", "must be in [1, 16]");
  if (!is_actor_resolution(s.resolution_px)) throw InputError(file, "actor.resolution_px", kActorResolutionRule);
  if (!(s.depth_far_m > 0)) throw InputError(file, "actor.depth_far_m", "must be positive");
  if (s.action_size != 3) throw InputError(file, "actor.action_size", "must be 3 (a translational velocity command)");
  return s;
}

}  // namespace avt
