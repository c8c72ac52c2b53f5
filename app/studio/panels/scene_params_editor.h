#pragma once
// Editors of the scene-wide parameters: chaser, camera, perturbations and episode rules.
#include "app/studio/widgets/widget_registry.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Each returns true when it changed its part of the scene.
bool edit_chaser(ChaserSpec& chaser);
bool edit_camera(CameraSpec& camera);
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& perturbations);
bool edit_episode(EpisodeSpec& episode);

}  // namespace avt
