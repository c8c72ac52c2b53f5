#pragma once
// What the recurrent continuous actor is (issue 30's RAMAVT row): which frames it reads and
// what it outputs. Plain data with a default next to every field; stored in every rtd3 file.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "agents/dqn/network_spec.h"

namespace avt {

struct ActorSpec {
  int window = 8;             // frames the recurrent core reads per decision, oldest first
  int resolution_px = 64;     // px, side of each RGB-D frame (resized, as for the Q-networks)
  double depth_far_m = 20.0;  // m, depth divisor: the camera's far clip (paper Eq. 16)
  int action_size = 3;        // outputs in [-1, 1]: the velocity command over its bound, in B
  // The head also reads the action flown last (zero at an episode's start): the chaser knows its
  // own command, which images alone do not show (they show only the relative motion).
  bool previous_action = false;

  // The frames as the DQN's encoder, history and replay store them: RGB-D, `window` deep.
  NetworkSpec frame_spec() const;
};

// The encoder halves the side four times (agents/rtd3/recurrent_actor.h): a multiple of 16 in
// [32, 256]. Shared by the file check and the trainer's --resolution check.
bool is_actor_resolution(int resolution_px);
inline constexpr const char* kActorResolutionRule = "must be a multiple of 16 in [32, 256]";

nlohmann::json to_json(const ActorSpec& spec);
// Throws InputError naming `file` and the field when one is missing or out of range.
ActorSpec actor_spec_from_json(const nlohmann::json& json, const std::string& file);

}  // namespace avt
