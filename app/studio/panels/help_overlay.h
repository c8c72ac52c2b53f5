#pragma once
// F1: the keys (simulation and the 11 teleoperation actions) and the mouse, over everything.
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_help_overlay(const PanelContext& ctx);

}  // namespace avt
