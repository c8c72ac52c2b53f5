#pragma once
// Editors of the scene-wide parameters: chaser, camera, perturbations and episode rules, one
// widget per row of the field tables (engine/scene/scene_fields.h), labelled with its JSON key.
#include "app/studio/widgets/widget_registry.h"
#include "engine/scene/scene_spec.h"

#include <optional>

namespace avt {

// Each returns true when it changed its part of the scene. Checkboxes are clickable by
// scripts as "editor/<key>" with dashes (editor/actuator-noise).
bool edit_chaser(WidgetRegistry& widgets, ChaserSpec& chaser);
bool edit_camera(WidgetRegistry& widgets, CameraSpec& camera);
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& perturbations);
bool edit_episode(WidgetRegistry& widgets, EpisodeSpec& episode);
// The sky of a real orbit: a checkbox adds or removes the whole `lighting` block (absent: the
// paper's sky, bit for bit), then its fields, its Earth and its eclipse.
bool edit_lighting(WidgetRegistry& widgets, std::optional<LightingSpec>& lighting);
// The camera and depth sensor models and their per-episode ranges.
bool edit_sensors(WidgetRegistry& widgets, SensorsSpec& sensors);
// The reference orbit and the relative dynamics (model free: free-floating, as the paper).
bool edit_orbit(WidgetRegistry& widgets, OrbitSpec& orbit);

}  // namespace avt
