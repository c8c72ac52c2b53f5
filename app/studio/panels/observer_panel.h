#pragma once
// The observer's 3D view: the engine's render of chaser and targets from the orbit camera,
// with the chaser camera's view frustum, this episode's paths, r*, and I's axes drawn over it,
// and on request the orbit's LVLH axes, flight direction, nadir and the sun line
// (panels/sky_overlay.h). Left drag orbits, right or middle drag pans, the wheel zooms, a click
// selects a target; on a target, drags move it, set its initial velocity or push it
// (panels/target_drag.h); on the sun gizmo, a drag turns the sun (panels/sun_drag.h).
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"
#include "app/studio/panels/sky_overlay.h"
#include "app/studio/panels/sun_drag.h"
#include "app/studio/panels/target_drag.h"

namespace avt {

class ObserverPanel {
 public:
  void draw(const PanelContext& ctx, const PanelRect& rect);

 private:
  // Mouse over the image: orbit, pan, zoom, or pick on a click without drag.
  void handle_mouse(const PanelContext& ctx, ImVec2 image_origin, float scale);
  // The gestures handle_mouse tries in turn; the first two return true while they hold the mouse.
  bool handle_sun_drag(const PanelContext& ctx, const ViewProjector& view);
  bool handle_target_drag(const PanelContext& ctx, const ViewProjector& view, ImVec2 image_origin, float scale);
  void handle_camera(const PanelContext& ctx, float scale);
  // Emits SelectTarget for the target under `mouse` in the id mask, if any.
  static void select_target_under(const PanelContext& ctx, ImVec2 mouse, ImVec2 image_origin, float scale);
  void draw_overlays(const PanelContext& ctx, ImVec2 image_origin, float scale) const;
  // The target under screen position `mouse` in the id mask, -1 for none.
  static int target_under(const SimSnapshot& s, ImVec2 mouse, ImVec2 origin, float scale);
  // Each target's centre as a named spot, "observer/target-I", for scripts.
  static void mark_targets(const PanelContext& ctx, const ViewProjector& view);

  // The sky overlay of this frame: the sun from the draft while the gizmo is held.
  SkyOverlay sky_overlay_of(const PanelContext& ctx) const;
  // The sun gizmo under screen position `mouse` (the sun line shown, a lighting block to edit).
  bool on_sun_gizmo(const PanelContext& ctx, const ViewProjector& view, ImVec2 mouse) const;

  float dragged_px_ = 0;  // px moved since the button went down (a click moves < 3 px)
  TargetDrag target_drag_;
  SunDrag sun_drag_;
};

}  // namespace avt
