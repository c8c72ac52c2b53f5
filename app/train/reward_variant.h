#pragma once
// The reward functions of paper Table 6, as edits of the scene's episode rules. All keep the
// distance term -lambda * e with e = |p_C_T - r*| and differ in the visibility term:
//   original   : r = (+1 in view | -5 out of view) - e          (Eq. 13-15)
//   no-visible : r = -e                                         (Eq. 18, "reward func 1")
//   pm1        : r = (+1 in view | -1 out of view) - e          (Eq. 20, "reward func 2")
// The paper prints Eq. 18 and 20 with "+ r_dist"; read literally that would reward moving
// away, so we take the distance term with the sign of Eq. 13. Evaluation always uses the
// original reward, so the rows of Table 6 are comparable.
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// Throws InputError naming --reward when `name` is unknown.
void apply_reward_variant(const std::string& name, EpisodeSpec& episode);

}  // namespace avt
