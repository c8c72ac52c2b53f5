#include "agents/manual/manual_agent.h"

#include <algorithm>

#include "engine/env/action_set.h"
#include "engine/io/input_error.h"

namespace avt {

int action_for_key(ManualKey key) {
  switch (key) {
    case ManualKey::D: return 1;
    case ManualKey::A: return 2;
    case ManualKey::F: return 3;
    case ManualKey::R: return 4;
    case ManualKey::W: return 5;
    case ManualKey::S: return 6;
    case ManualKey::C: return 7;
    case ManualKey::Z: return 8;
    case ManualKey::E: return 9;
    case ManualKey::Q: return 10;
  }
  return 0;
}

void ManualAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  release_all();
  telemetry_ = AgentTelemetry{};
}

void ManualAgent::press(ManualKey key) {
  // A repeated press (auto-repeat) moves the key to the top instead of stacking it twice.
  release(key);
  held_keys_.push_back(key);
}

void ManualAgent::release(ManualKey key) { std::erase(held_keys_, key); }

void ManualAgent::set_held_action(int action) {
  if (action < 0 || action >= kActionCount)
    throw InputError("manual control", "action",
                     "must be in 0.." + std::to_string(kActionCount - 1) + ", got " + std::to_string(action));
  button_action_ = action;
}

void ManualAgent::release_all() {
  held_keys_.clear();
  button_action_ = 0;
}

int ManualAgent::held_action() const { return held_keys_.empty() ? button_action_ : action_for_key(held_keys_.back()); }

ChaserCommand ManualAgent::act(const Observation&) { return command_from_action(held_action(), chaser_); }

}  // namespace avt
