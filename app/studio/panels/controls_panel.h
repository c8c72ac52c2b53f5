#pragma once
// Simulation controls: play/pause, single step, reset (applying scene edits), and speed from
// x0.25 to x8 or as fast as possible. Keys as in MuJoCo's simulate: Space, Right, Backspace.
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_controls_panel(const PanelContext& ctx, const PanelRect& rect);

}  // namespace avt
