#pragma once
// `avt train --randomise`: the conditions of each training episode, drawn from its seed, so
// that a network learns under the perturbations of Table 3 and the sky of a real orbit
// rather than under the paper's one calm, fixed-sun sky. Validation always runs the base
// scene's own conditions (app/train/validation_eval.h).
//   none           the base scene as it is (the paper's training)
//   perturbations  actuator noise and time delay each on with probability 1/2, blur level
//                  uniform in 0..4 (Table 3's settings)
//   sky            with probability 0.6 a lit sky: the sun anywhere (randomisation.lighting),
//                  irradiance U(0.3, 1.5), the Earth in the sky with probability 0.3 (behind the
//                  target half the time), a 30 s eclipse with probability 0.2; and, with
//                  probability 1/2, the camera and depth models with sensors.randomise
//   all            both
#include <cstdint>
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

enum class ConditionDraw { None, Perturbations, Sky, All };

// Parses --randomise; InputError naming the flag otherwise.
ConditionDraw parse_condition_draw(const std::string& text);

// The scene of one training episode: `scene` with its conditions drawn from `seed` (only
// `perturbations`, `lighting`, `sensors` and `randomisation` change, so an Environment of
// `scene` takes it through change_conditions).
SceneSpec episode_conditions(const SceneSpec& scene, ConditionDraw draw, std::uint64_t seed);

}  // namespace avt
