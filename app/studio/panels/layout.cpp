#include "app/studio/panels/layout.h"

#include <algorithm>

namespace avt {

namespace {
constexpr float kStatusHeightPx = 26;
constexpr float kTeleopWidthPx = 236;
constexpr float kControlsHeightPx = 124;
constexpr float kRecordingHeightPx = 104;
}  // namespace

StudioLayout studio_layout(ImVec2 display) {
  StudioLayout l;
  const float body_h = std::max(100.0f, display.y - kStatusHeightPx);
  // Three columns: editor, world views, camera and agent.
  const float left_w = std::clamp(display.x * 0.23f, 300.0f, 420.0f);
  const float right_w = std::clamp(display.x * 0.30f, 380.0f, 560.0f);
  const float centre_w = std::max(200.0f, display.x - left_w - right_w);
  const float centre_x = left_w, right_x = left_w + centre_w;

  l.editor = {{0, 0}, {left_w, body_h}};
  // Centre: the observer on top, plots and teleop below.
  const float observer_h = body_h * 0.64f;
  l.observer = {{centre_x, 0}, {centre_w, observer_h}};
  l.plots = {{centre_x, observer_h}, {centre_w - kTeleopWidthPx, body_h - observer_h}};
  l.teleop = {{right_x - kTeleopWidthPx, observer_h}, {kTeleopWidthPx, body_h - observer_h}};
  // Right: the camera pair (two square images side by side), controls, agent, recording.
  const float camera_h = (right_w - 24) / 2 + 86;
  l.camera = {{right_x, 0}, {right_w, camera_h}};
  l.controls = {{right_x, camera_h}, {right_w, kControlsHeightPx}};
  const float agent_y = camera_h + kControlsHeightPx;
  const float agent_h = std::max(80.0f, body_h - agent_y - kRecordingHeightPx);
  l.agent = {{right_x, agent_y}, {right_w, agent_h}};
  l.recording = {{right_x, agent_y + agent_h}, {right_w, kRecordingHeightPx}};
  l.status = {{0, body_h}, {display.x, kStatusHeightPx}};
  l.study = {{centre_x, 0}, {centre_w, body_h}};
  return l;
}

}  // namespace avt
