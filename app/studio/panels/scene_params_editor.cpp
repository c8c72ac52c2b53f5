#include "app/studio/panels/scene_params_editor.h"

#include "app/studio/panels/spec_field_widgets.h"

namespace avt {

bool edit_chaser(WidgetRegistry& widgets, ChaserSpec& chaser) { return edit_fields(widgets, chaser); }
bool edit_camera(WidgetRegistry& widgets, CameraSpec& camera) { return edit_fields(widgets, camera); }
bool edit_perturbations(WidgetRegistry& widgets, PerturbationSpec& p) { return edit_fields(widgets, p); }
bool edit_episode(WidgetRegistry& widgets, EpisodeSpec& episode) { return edit_fields(widgets, episode); }

}  // namespace avt
