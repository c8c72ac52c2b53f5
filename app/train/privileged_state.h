#pragma once
// What the recurrent TD3's critics see during training and the actor never does: the step's
// true relative state, from StepInfo. With it the critics learn a Markov value cheaply, while
// the actor must infer the same quantities from its frames (asymmetric actor-critic).
#include <array>

#include "engine/env/observation.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// [0..2]  m,   p_C_T - r*: the tracking error in C
// [3..5]  m/s, the target's velocity in C axes
// [6..8]  m/s, the chaser's velocity in C axes (its last command, in velocity actuation)
// [9]     1 when the target is in view, else 0
// [10]    the lost count over the patience W: the delayed ending's clock
inline constexpr int kPrivilegedStateSize = 11;
using PrivilegedState = std::array<float, kPrivilegedStateSize>;

PrivilegedState privileged_state(const StepInfo& info, const EpisodeSpec& episode);

}  // namespace avt
