#pragma once
// The observer's sun gizmo (docs/studio.md, "Observer"): a left drag on the sun marker turns the
// sun, kSunDegPerPx of azimuth per pixel to the right and of elevation per pixel up, measured
// from the drag's start, through the same scene edit as the Lighting section's fields (one
// undoable edit per drag, applied live to the running episode). A scene that gives the sun
// as a direction in I keeps doing so; the angles are those of the line of sight at reset.
#include <imgui.h>

#include <Eigen/Core>

#include "app/studio/panels/panel_context.h"
#include "engine/env/episode_lighting.h"

namespace avt {

constexpr double kSunDegPerPx = 0.5;  // deg of azimuth or elevation per screen pixel dragged

// The angles after a drag of (dx, dy) screen px from `start`: azimuth wrapped into
// (-180, 180], elevation held within [-90, 90].
SunAngles dragged_sun_angles(const SunAngles& start, double dx_px, double dy_px);
// The block's sun as angles from the line of sight at reset (sky.T_I_C0 to sky.p_I_target0_m).
SunAngles sun_angles_of(const LightingSpec& lighting, const SkyView& sky);
// Puts the block's sun at `angles`: the angles, or the direction in I they give when the block
// gives one.
void set_sun_angles(LightingSpec& lighting, const SunAngles& angles, const SkyView& sky);
// Sunlight's travel direction in I for the block (sun_direction_I, or from its angles).
Eigen::Vector3d sun_direction_of(const LightingSpec& lighting, const SkyView& sky);

class SunDrag {
 public:
  // The button went down on the gizmo at `mouse`: the draft's sun now is the drag's start.
  void begin(const UiModel& model, const SkyView& sky, ImVec2 mouse);
  // A frame of the drag: the draft with the turned sun, when it moved.
  void update(const PanelContext& ctx, ImVec2 mouse);
  void end() { active_ = false; }
  bool active() const { return active_; }

 private:
  bool active_ = false;
  ImVec2 press_{0, 0};   // px, where the drag began
  SunAngles start_;      // the sun then
  SunAngles sent_;       // the sun of the last edit sent
  SkyView sky_;          // the line of sight the angles are from
};

}  // namespace avt
