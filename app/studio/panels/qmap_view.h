#pragma once
// The Study panel's spatial Q map: the controls of a sweep (plane, extent, spacing), its
// progress, and the eleven Q heatmaps and the greedy-action map as textures. Hovering a cell
// shows its Q-values; clicking it moves the tracked target there (ui::PlaceTarget).
#include "app/studio/panels/panel_context.h"
#include "app/study/spatial_qmap_request.h"

namespace avt {

struct QmapControls {
  bool plane_xz = false;     // x-z at the target's height, else x-y at its depth
  float half_width_m = 2.0f; // m
  float grid_step_m = 0.5f;  // m
};

void draw_qmap_view(const PanelContext& ctx, QmapControls& controls);
// A sweep of this moment, as the Sweep button asks for it.
ui::SweepQmap sweep_request(const SimSnapshot& snapshot, const QmapControls& controls);

}  // namespace avt
