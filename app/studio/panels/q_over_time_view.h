#pragma once
// The Study panel's "Q over time": a heatmap of actions (rows) x the episode's last decisions
// (columns), each column on its own colour scale so the ranking of the actions shows at every
// step; the greedy action marked by a white dot, the chosen one by a black frame. Hovering a
// cell shows its values.
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_q_over_time(const PanelContext& ctx, float height_px);

}  // namespace avt
