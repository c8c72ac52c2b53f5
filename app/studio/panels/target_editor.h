#pragma once
// Editor of one target: model or mesh, scale and mass, motion preset (the six Fig. 16
// patterns, drift, tumble), and the initial state, fixed (position, attitude, velocity, spin)
// or random (the paper's distribution).
#include "app/studio/widgets/widget_registry.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// True when `target` was changed.
bool edit_target(WidgetRegistry& widgets, TargetSpec& target);

}  // namespace avt
