#pragma once
// Editors of the scene-wide parameters: chaser, camera, perturbations and episode rules, one
// widget per row of the field tables (engine/scene/scene_fields.h), labelled with its JSON key.
#include "app/studio/widgets/widget_registry.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Each returns true when it changed its part of the scene. Checkboxes are clickable by
// scripts as "editor/<key>" with dashes (editor/actuator-noise).
bool edit_chaser(WidgetRegistry& widgets, ChaserSpec& chaser);
bool edit_camera(WidgetRegistry& widgets, CameraSpec& camera);
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& perturbations);
bool edit_episode(WidgetRegistry& widgets, EpisodeSpec& episode);

}  // namespace avt
