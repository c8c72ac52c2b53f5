#pragma once
// The observer's sky and orbit overlays (docs/studio.md, "Observer"): the reference orbit's
// LVLH axes at the tracked target (x_L radial red, y_L along-track green, z_L orbit normal
// blue), the direction of flight (+y_L) from the reference point (I's origin), the nadir line
// from the chaser towards the Earth (-x_L; and the lighting block's Earth when it is elsewhere),
// and the sun line from the tracked target towards the sun, ending in the sun gizmo
// (panels/sun_drag.h). The geometry is computed in I first (tests check it), then drawn.
#include <imgui.h>

#include <Eigen/Core>
#include <vector>

#include "app/studio/panels/view_projector.h"
#include "app/studio/sim/sim_snapshot.h"

namespace avt {

constexpr double kLvlhAxisLengthM = 1.5;  // m, the LVLH axes drawn at the target
constexpr double kSkyLineLengthM = 4.0;   // m, the flight arrow, nadir and sun lines

struct OverlayLine {
  Eigen::Vector3d from_I_m = Eigen::Vector3d::Zero();  // m, in I
  Eigen::Vector3d to_I_m = Eigen::Vector3d::Zero();    // m, in I
  ImU32 colour = 0;
  const char* label = "";  // drawn beyond the end
  bool arrow = false;      // an arrowhead at the end
};

struct SkyOverlay {
  std::vector<OverlayLine> orbit;  // x_L, y_L, z_L at the target, then the flight arrow, then nadir (and Earth)
  OverlayLine sun;                 // from the target towards the sun; the gizmo sits at its end
};

// Column k is axis k of L in I coordinates (R_L_I's transpose).
Eigen::Matrix3d lvlh_axes_I(const Eigen::Matrix3d& R_L_I);
// The overlay of `sky` for a tracked target and a chaser at these positions (m, in I), with the
// sunlight travelling along `sun_direction_I` (the episode's, or the one being dragged).
SkyOverlay sky_overlay(const SkyView& sky, const Eigen::Vector3d& p_I_target_m, const Eigen::Vector3d& p_I_chaser_m,
                       const Eigen::Vector3d& sun_direction_I);

void draw_overlay_line(ImDrawList& list, const ViewProjector& view, const OverlayLine& line);
// The sun gizmo: a disc with rays, brighter while held.
void draw_sun_marker(ImDrawList& list, ImVec2 centre, bool held);

}  // namespace avt
