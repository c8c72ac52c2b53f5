#pragma once
// This episode over time: reward, tracking error e, distance |p_C_T| and in-view.
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_plots_panel(const PanelContext& ctx, const PanelRect& rect);

}  // namespace avt
