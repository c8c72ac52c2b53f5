#pragma once
// Recording: MP4 of the whole window or of the chaser camera, screenshots, and the current
// episode's trajectory CSV, all into the studio's output folder.
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_recording_panel(const PanelContext& ctx, const PanelRect& rect);

}  // namespace avt
