#pragma once
// The step as a function of the tiers, in the style of MuJoCo's mj_step(model, data):
//   step(world, state, command) advances `state` by one control period on `world` and
//   returns what that step observed, rewarded and ended.
// For code that holds states as values: searches that branch one state into many, studies
// that set a state and look, tests. A loop that only goes forward should keep an Environment,
// which skips the restore below.
//
// How: each thread keeps one Environment on the last world it was given, as scratch (Bullet's
// dynamics world and the camera's render targets). A call restores `state` into it, steps and
// snapshots it back. So a call costs one Environment::step plus a restore, which renders the
// camera once more. The result equals Environment::step from the same state bit for bit while
// no contact is in progress (the restore contract, engine/physics/world.h).
//
// Failure policy: the same as Environment::step's. Call it on the thread that renders `world`
// (the environments of one compiled world share its GL context).
#include <memory>

#include "engine/env/chaser_command.h"
#include "engine/env/compiled_world.h"
#include "engine/env/episode_state.h"
#include "engine/env/observation.h"

namespace avt {

// `state` must come from an environment on `world` (a snapshot, or a reset below). The result
// refers to this thread's scratch: it stays valid until the thread's next call.
const StepResult& step(const std::shared_ptr<const CompiledWorld>& world, EpisodeState& state,
                       const ChaserCommand& command);

// The state of a new episode of `world` with `seed`, as Environment::reset(seed) leaves it.
EpisodeState reset_state(const std::shared_ptr<const CompiledWorld>& world, std::uint64_t seed);

}  // namespace avt
