#pragma once
// The chaser camera: what the agent sees (RGB) and its depth in a colour map, with the agent's
// box and estimate (PBVS telemetry) and, optionally, the ground-truth box and centre.
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_camera_panel(const PanelContext& ctx, const PanelRect& rect);

}  // namespace avt
