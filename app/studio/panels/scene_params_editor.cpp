#include "app/studio/panels/scene_params_editor.h"

#include "app/studio/panels/spec_field_widgets.h"

namespace avt {

bool edit_chaser(WidgetRegistry& widgets, ChaserSpec& chaser) { return edit_fields(widgets, chaser); }
bool edit_camera(WidgetRegistry& widgets, CameraSpec& camera) { return edit_fields(widgets, camera); }
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& p) { return edit_fields(widgets, p); }
bool edit_episode(WidgetRegistry& widgets, EpisodeSpec& episode) { return edit_fields(widgets, episode); }

namespace {
// A nested object's fields under a tree node (its own ID scope: keys such as `enabled` recur).
template <typename S>
bool edit_nested(WidgetRegistry& widgets, const char* key, S& spec) {
  if (!ImGui::TreeNode(key)) return false;
  const bool changed = edit_fields(widgets, spec);
  ImGui::TreePop();
  return changed;
}
}  // namespace

bool edit_lighting(WidgetRegistry& widgets, std::optional<LightingSpec>& lighting) {
  bool on = lighting.has_value();
  bool changed = named_checkbox(widgets, "editor/lighting", "lighting block", &on);
  if (changed) {
    if (on)
      lighting.emplace();
    else
      lighting.reset();
  }
  if (!lighting) return changed;
  changed |= edit_fields(widgets, *lighting);
  changed |= edit_nested(widgets, "earth", lighting->earth);
  changed |= edit_nested(widgets, "eclipse", lighting->eclipse);
  return changed;
}

bool edit_sensors(WidgetRegistry& widgets, SensorsSpec& sensors) {
  bool changed = edit_nested(widgets, "camera", sensors.camera);
  changed |= edit_nested(widgets, "depth", sensors.depth);
  changed |= edit_nested(widgets, "randomise", sensors.randomise);
  return changed;
}

bool edit_orbit(WidgetRegistry& widgets, OrbitSpec& orbit) { return edit_fields(widgets, orbit); }

}  // namespace avt
