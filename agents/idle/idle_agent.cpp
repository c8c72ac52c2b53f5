#include "agents/idle/idle_agent.h"

#include "engine/env/action_set.h"

namespace avt {

ChaserCommand IdleAgent::act(const Observation&) { return command_from_action(0, chaser_); }

}  // namespace avt
