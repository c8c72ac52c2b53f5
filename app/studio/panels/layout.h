#pragma once
// The cockpit layout: every panel's rectangle for a window size. Fixed (panels neither move
// nor overlap), so a screenshot always shows every panel and scripts find widgets again.
#include <imgui.h>

namespace avt {

struct PanelRect {
  ImVec2 position;  // px, top-left corner
  ImVec2 size;      // px
};

struct StudioLayout {
  PanelRect editor;     // left column: the scene editor
  PanelRect observer;   // centre: the 3D observer view
  PanelRect plots;      // centre bottom: reward, e, distance, in view
  PanelRect teleop;     // centre bottom right: the 11 action buttons
  PanelRect camera;     // right: chaser camera RGB and depth
  PanelRect controls;   // right: play, step, reset, speed
  PanelRect agent;      // right: agent switcher and telemetry
  PanelRect recording;  // right: videos, screenshots, trajectory export
  PanelRect status;     // bottom bar
  PanelRect study;      // the whole centre column, when the Study panel replaces observer, plots and teleop
};

StudioLayout studio_layout(ImVec2 display_px);

}  // namespace avt
